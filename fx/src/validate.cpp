#include "fx/validate.h"

#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <map>
#include <set>
#include <vector>

namespace fx {

std::optional<Profile> parse_profile(const std::string& name) {
  // vs_1_1 vs_2_0 vs_2_a vs_2_sw vs_3_0 vs_3_sw ps_1_1..ps_1_4 ps_2_0 ps_2_a ps_2_b ps_2_sw
  // ps_3_0 ps_3_sw, and the D3D10+ spellings vs_4_0 vs_4_1 vs_5_0 (and *_level_9_x).
  static const std::set<std::string> kKnown = {
      "vs_1_1",          "vs_2_0", "vs_2_a",           "vs_2_sw",          "vs_3_0",
      "vs_3_sw",         "ps_1_1", "ps_1_2",           "ps_1_3",           "ps_1_4",
      "ps_2_0",          "ps_2_a", "ps_2_b",           "ps_2_sw",          "ps_3_0",
      "ps_3_sw",         "vs_4_0", "vs_4_1",           "vs_5_0",           "ps_4_0",
      "ps_4_1",          "ps_5_0", "vs_4_0_level_9_1", "vs_4_0_level_9_3", "ps_4_0_level_9_1",
      "ps_4_0_level_9_3"};
  if (!kKnown.count(name)) return std::nullopt;
  Profile p;
  p.name = name;
  p.stage = name[0] == 'v' ? Stage::Vertex : Stage::Pixel;
  p.major = name[3] - '0';
  p.minor = std::isdigit(static_cast<unsigned char>(name[5])) ? name[5] - '0' : 0;
  return p;
}

// The scalar operations D3D9's preshaders evaluate on the CPU for state values.
std::optional<double> eval_intrinsic(const std::string& name, const std::vector<double>& a) {
  auto one = [&](double (*f)(double)) -> std::optional<double> {
    if (a.size() != 1) return std::nullopt;
    double v = f(a[0]);
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
  };
  auto two = [&](double (*f)(double, double)) -> std::optional<double> {
    if (a.size() != 2) return std::nullopt;
    double v = f(a[0], a[1]);
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
  };
  using D = double;
  static const std::map<std::string, D (*)(D)> kOne = {
      {"abs", [](D x) { return std::fabs(x); }},
      {"exp", [](D x) { return std::exp(x); }},
      {"exp2", [](D x) { return std::exp2(x); }},
      {"log", [](D x) { return std::log(x); }},
      {"log2", [](D x) { return std::log2(x); }},
      {"log10", [](D x) { return std::log10(x); }},
      {"sqrt", [](D x) { return std::sqrt(x); }},
      {"rsqrt", [](D x) { return 1.0 / std::sqrt(x); }},
      {"rsq", [](D x) { return 1.0 / std::sqrt(x); }},
      {"rcp", [](D x) { return 1.0 / x; }},
      {"sin", [](D x) { return std::sin(x); }},
      {"cos", [](D x) { return std::cos(x); }},
      {"tan", [](D x) { return std::tan(x); }},
      {"asin", [](D x) { return std::asin(x); }},
      {"acos", [](D x) { return std::acos(x); }},
      {"atan", [](D x) { return std::atan(x); }},
      {"sinh", [](D x) { return std::sinh(x); }},
      {"cosh", [](D x) { return std::cosh(x); }},
      {"tanh", [](D x) { return std::tanh(x); }},
      {"floor", [](D x) { return std::floor(x); }},
      {"ceil", [](D x) { return std::ceil(x); }},
      {"round", [](D x) { return std::round(x); }},
      {"trunc", [](D x) { return std::trunc(x); }},
      {"frac", [](D x) { return x - std::floor(x); }},
      {"saturate", [](D x) { return std::clamp(x, 0.0, 1.0); }},
      {"sign", [](D x) { return D((x > 0) - (x < 0)); }},
      {"degrees", [](D x) { return x * 180.0 / 3.14159265358979323846; }},
      {"radians", [](D x) { return x * 3.14159265358979323846 / 180.0; }},
  };
  static const std::map<std::string, D (*)(D, D)> kTwo = {
      {"min", [](D x, D y) { return std::min(x, y); }},
      {"max", [](D x, D y) { return std::max(x, y); }},
      {"pow", [](D x, D y) { return std::pow(x, y); }},
      {"atan2", [](D y, D x) { return std::atan2(y, x); }},
      {"fmod", [](D x, D y) { return std::fmod(x, y); }},
      {"step", [](D edge, D x) { return x >= edge ? 1.0 : 0.0; }},
      {"dot", [](D x, D y) { return x * y; }},  // scalars only here
  };
  if (auto f = kOne.find(name); f != kOne.end()) return one(f->second);
  if (auto f = kTwo.find(name); f != kTwo.end()) return two(f->second);
  if (a.size() == 3 && name == "lerp") return a[0] + (a[1] - a[0]) * a[2];
  if (a.size() == 3 && name == "clamp") return std::clamp(a[0], std::min(a[1], a[2]), a[2]);
  if (a.size() == 3 && name == "mad") return a[0] * a[1] + a[2];
  if (a.size() == 3 && name == "smoothstep") {
    double t = std::clamp((a[2] - a[0]) / (a[1] - a[0]), 0.0, 1.0);
    return std::isfinite(t) ? std::optional<double>(t * t * (3 - 2 * t)) : std::nullopt;
  }
  return std::nullopt;
}

bool is_state_intrinsic(const std::string& name) {
  static const std::set<std::string> kNames = {
      "abs",   "exp",   "exp2",  "log",   "log2",     "log10",   "sqrt",  "rsqrt", "rsq",
      "rcp",   "sin",   "cos",   "tan",   "asin",     "acos",    "atan",  "sinh",  "cosh",
      "tanh",  "floor", "ceil",  "round", "trunc",    "frac",    "saturate", "sign", "degrees",
      "radians", "min", "max",   "pow",   "atan2",    "fmod",    "step",  "dot",   "lerp",
      "clamp", "mad",   "smoothstep"};
  return kNames.count(name) != 0;
}

namespace {

// Scalars an initializer holds, in declaration order: {{1, 2, 3}, 4} and float3(1, 2, 3) alike.
bool flatten_initializer(const Effect& fx, const Expr& e, std::vector<double>& out) {
  if (e.kind == Expr::Kind::InitList ||
      (e.kind == Expr::Kind::Call && builtin_type(e.text) && e.name != "cast")) {
    for (const auto& c : e.children)
      if (!flatten_initializer(fx, *c, out)) return false;
    return true;
  }
  auto v = eval_number(fx, e, nullptr);
  if (!v) return false;
  out.push_back(*v);
  return true;
}

uint32_t scalar_count(const Effect& fx, const Type& type, const std::vector<uint32_t>& dims,
                      int depth = 0) {
  uint32_t n = 1;
  for (uint32_t d : dims) n *= std::max(1u, d);
  if (type.is_numeric()) return n * type.rows * type.cols;
  const Struct* s = type.base == BaseType::Struct ? fx.find_struct(type.name) : nullptr;
  if (!s || depth > 8) return 0;
  uint32_t members = 0;
  for (const StructMember& m : s->members)
    members += scalar_count(fx, m.type, m.array_dims, depth + 1);
  return n * members;
}

// s.member, a[i] and v.y of a variable with an initializer: its scalar value.
std::optional<double> eval_element(const Effect& fx, const Expr& e) {
  std::vector<const Expr*> chain;
  const Expr* base = &e;
  while (base->kind == Expr::Kind::Member || base->kind == Expr::Kind::Index) {
    chain.push_back(base);
    base = base->children[0].get();
  }
  if (base->kind != Expr::Kind::Name) return std::nullopt;
  const Variable* v = fx.find_variable(base->text);
  if (!v || !v->initializer) return std::nullopt;
  Type type = v->type;
  std::vector<uint32_t> dims = v->array_dims;
  uint32_t offset = 0;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Expr& step = **it;
    if (step.kind == Expr::Kind::Index) {
      auto k = eval_number(fx, *step.children[1], nullptr);
      if (!k || *k < 0) return std::nullopt;
      if (!dims.empty()) {
        dims.erase(dims.begin());
        offset += uint32_t(*k) * scalar_count(fx, type, dims);
      } else if (type.is_numeric() && type.is_matrix) {
        offset += uint32_t(*k) * type.cols;  // a matrix row
        type.is_matrix = false;
        type.rows = 1;
      } else if (type.is_numeric() && type.cols > 1) {
        offset += uint32_t(*k);
        type.cols = 1;
      } else {
        return std::nullopt;
      }
    } else if (type.base == BaseType::Struct && dims.empty()) {
      const Struct* s = fx.find_struct(type.name);
      if (!s) return std::nullopt;
      bool found = false;
      for (const StructMember& m : s->members) {
        if (m.name == step.text) {
          type = m.type;
          dims = m.array_dims;
          found = true;
          break;
        }
        offset += scalar_count(fx, m.type, m.array_dims);
      }
      if (!found) return std::nullopt;
    } else if (type.is_numeric() && !type.is_matrix && dims.empty() && step.text.size() == 1) {
      size_t c = std::string("xyzw").find(step.text[0]);
      if (c == std::string::npos) c = std::string("rgba").find(step.text[0]);
      if (c == std::string::npos || c >= type.cols) return std::nullopt;
      offset += uint32_t(c);
      type.cols = 1;
    } else {
      return std::nullopt;
    }
  }
  if (!dims.empty() || !type.is_numeric() || type.rows * type.cols != 1) return std::nullopt;
  std::vector<double> flat;
  if (!flatten_initializer(fx, *v->initializer, flat) || offset >= flat.size())
    return std::nullopt;
  return flat[offset];
}

}  // namespace

const Expr& state_value(const StateInfo& info, const Expr& e) {
  bool takes_object = info.kind == ValueKind::Texture || info.kind == ValueKind::Sampler ||
                      info.kind == ValueKind::VertexShader || info.kind == ValueKind::PixelShader ||
                      info.kind == ValueKind::GeometryShader;
  if (!takes_object && e.kind == Expr::Kind::TextureRef && !e.children.empty())
    return *e.children[0];
  return e;
}

std::optional<double> eval_number(const Effect& fx, const Expr& e, const StateInfo* state,
                                  const ValueLookup* values) {
  // <param> names a parameter in a numeric state as (param) does.
  if (e.kind == Expr::Kind::TextureRef && !e.children.empty() &&
      (!state || &state_value(*state, e) != &e))
    return eval_number(fx, *e.children[0], state, values);
  auto sub = [&](size_t i) { return eval_number(fx, *e.children[i], state, values); };
  switch (e.kind) {
    case Expr::Kind::Int: {
      const char* s = e.text.c_str();
      char* end = nullptr;
      unsigned long long v = std::strtoull(s, &end, 0);
      return double(v);
    }
    case Expr::Kind::Float:
      return std::strtod(e.text.c_str(), nullptr);
    case Expr::Kind::Bool:
      // A state may spell true / false its own way (ColorWriteEnable = true is every channel).
      if (state)
        if (auto v = find_state_value(*state, e.text)) return double(*v);
      return e.text == "true" ? 1.0 : 0.0;
    case Expr::Kind::Name: {
      if (state) {
        if (auto v = find_state_value(*state, e.text)) return double(*v);
      }
      if (iequals(e.text, "TRUE")) return 1.0;
      if (iequals(e.text, "FALSE")) return 0.0;
      if (values && *values)
        if (auto v = (*values)(e.text)) return v;
      const Variable* v = fx.find_variable(e.text);
      if (v && v->initializer && v->type.is_numeric() && v->array_dims.empty() &&
          v->type.rows * v->type.cols == 1)
        return eval_number(fx, *v->initializer, nullptr);
      return std::nullopt;
    }
    case Expr::Kind::Unary: {
      auto a = sub(0);
      if (!a) return std::nullopt;
      if (e.text == "-") return -*a;
      if (e.text == "+") return *a;
      if (e.text == "!") return *a == 0 ? 1.0 : 0.0;
      if (e.text == "~") return double(~uint32_t(int64_t(*a)));
      return std::nullopt;
    }
    case Expr::Kind::Binary: {
      auto a = sub(0), b = sub(1);
      if (!a || !b) return std::nullopt;
      const std::string& op = e.text;
      uint32_t ia = uint32_t(int64_t(*a)), ib = uint32_t(int64_t(*b));
      if (op == "+") return *a + *b;
      if (op == "-") return *a - *b;
      if (op == "*") return *a * *b;
      if (op == "/") return *b == 0 ? std::nullopt : std::optional<double>(*a / *b);
      if (op == "%") return ib == 0 ? std::nullopt : std::optional<double>(double(ia % ib));
      if (op == "|") return double(ia | ib);
      if (op == "&") return double(ia & ib);
      if (op == "^") return double(ia ^ ib);
      if (op == "<<") return ib < 32 ? std::optional<double>(double(ia << ib)) : std::nullopt;
      if (op == ">>") return ib < 32 ? std::optional<double>(double(ia >> ib)) : std::nullopt;
      if (op == "==") return double(*a == *b);
      if (op == "!=") return double(*a != *b);
      if (op == "<") return double(*a < *b);
      if (op == ">") return double(*a > *b);
      if (op == "<=") return double(*a <= *b);
      if (op == ">=") return double(*a >= *b);
      if (op == "&&") return double(*a != 0 && *b != 0);
      if (op == "||") return double(*a != 0 || *b != 0);
      return std::nullopt;
    }
    case Expr::Kind::Member:
    case Expr::Kind::Index:
      return eval_element(fx, e);
    case Expr::Kind::Ternary: {
      auto c = sub(0);
      if (!c) return std::nullopt;
      return *c != 0 ? sub(1) : sub(2);
    }
    case Expr::Kind::Call: {
      if (e.name == "cast" || (e.children.size() == 1 && builtin_type(e.text))) return sub(0);
      std::vector<double> args;
      for (size_t i = 0; i < e.children.size(); ++i) {
        auto a = sub(i);
        if (!a) return std::nullopt;
        args.push_back(*a);
      }
      return eval_intrinsic(e.text, args);
    }
    default:
      return std::nullopt;
  }
}

namespace {

class Validator {
 public:
  Validator(const Effect& fx, Diagnostics& d) : fx_(fx), diags_(d) {}

  void run() {
    for (const Variable& v : fx_.variables) {
      if (v.initializer && v.initializer->kind == Expr::Kind::SamplerState) {
        if (v.type.base != BaseType::Sampler)
          diags_.error(v.initializer->loc, "sampler_state initializes '" + v.name +
                                               "', which is a " + v.type.name + ", not a sampler");
        for (const StateAssignment& s : v.initializer->states) sampler_block_state(s);
      }
      if ((v.type.base == BaseType::VertexShader || v.type.base == BaseType::PixelShader) &&
          v.initializer)
        shader_variable(v);
    }
    std::set<std::string> technique_names;
    for (const Technique& t : fx_.techniques) {
      // D3DX compiles both (MikuMikuEffect files tell such techniques apart by annotations);
      // looked up by name, the first is found.
      if (!t.name.empty() && !technique_names.insert(t.name).second)
        diags_.warning(t.loc,
                       "technique '" + t.name +
                           "' is defined twice: both are kept, and its name finds the first");
      for (const Pass& p : t.passes)
        for (const StateAssignment& s : p.states) pass_state(s);
    }
    std::set<std::string> globals;
    for (const Variable& v : fx_.variables)
      if (!globals.insert(v.name).second)
        diags_.error(v.loc, "'" + v.name + "' is declared twice at file scope");
  }

 private:
  void sampler_block_state(const StateAssignment& s) {
    const StateInfo* info = find_sampler_state(s.name);
    if (!info) {
      unknown_state(s, "sampler state", true);
      return;
    }
    if (s.index)
      diags_.error(s.loc, "sampler state '" + s.name + "' takes no index inside sampler_state");
    value(*info, s);
  }

  void pass_state(const StateAssignment& s) {
    const StateInfo* info = find_pass_state(s.name);
    if (!info) {
      unknown_state(s, "state", false);
      return;
    }
    if (s.index) {
      if (info->index_limit == 0) {
        diags_.error(s.loc, "state '" + std::string(info->name) + "' takes no index");
      } else if (auto ix = eval_number(fx_, *s.index, nullptr)) {
        if (*ix < 0 || *ix >= info->index_limit || *ix != std::floor(*ix))
          diags_.error(s.index->loc, "index " + format(*ix) + " of state '" +
                                         std::string(info->name) + "' is out of range 0.." +
                                         std::to_string(info->index_limit - 1));
      } else {
        diags_.error(s.index->loc,
                     "the index of state '" + std::string(info->name) + "' must be a constant");
      }
    }
    value(*info, s);
  }

  void unknown_state(const StateAssignment& s, const char* what, bool sampler_block) {
    std::string msg = std::string("unknown ") + what + " '" + s.name + "'";
    std::string hint = suggest_state(s.name, sampler_block);
    if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
    diags_.error(s.loc, msg);
  }

  static std::string format(double v) {
    if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(int64_t(v));
    return std::to_string(v);
  }

  void value(const StateInfo& info, const StateAssignment& s) {
    const Expr& e = state_value(info, *s.value);
    const std::string name(info.name);
    switch (info.kind) {
      case ValueKind::VertexShader:
      case ValueKind::PixelShader:
      case ValueKind::GeometryShader:
        shader_value(info, e);
        break;
      case ValueKind::Texture:
        texture_value(e, name);
        break;
      case ValueKind::Sampler: {
        const Expr* n = &e;
        if (n->kind != Expr::Kind::Name) {
          diags_.error(e.loc,
                       "state '" + name + "' expects a sampler, found '" + expr_to_hlsl(e) + "'");
          break;
        }
        const Variable* v = fx_.find_variable(n->text);
        if (!v || v->type.base != BaseType::Sampler)
          diags_.error(e.loc, "'" + n->text + "' is not a sampler");
        break;
      }
      case ValueKind::Enum:
      case ValueKind::Flags:
      case ValueKind::Bool:
      case ValueKind::Dword:
      case ValueKind::Float:
      case ValueKind::Color:
        scalar_value(info, e);
        break;
      case ValueKind::Float4:
      case ValueKind::Matrix:
        vector_value(info, e);
        break;
    }
    if (info.support == Support::Rejected && info.kind != ValueKind::GeometryShader) {
      auto v = eval_number(fx_, e, &info);
      bool is_default = v && uint32_t(int64_t(*v)) == info.default_value;
      if (info.kind == ValueKind::Float && v) is_default = *v == 0 && info.default_value == 0;
      // fxc takes the state: fx9 compiles the effect and says what it will not emulate.
      if (!is_default)
        diags_.warning(s.loc, "state '" + name + "' is not emulated and is ignored: " +
                                  std::string(info.reason));
    }
    if (info.kind == ValueKind::GeometryShader && e.kind != Expr::Kind::Null)
      diags_.error(s.loc, "state 'GeometryShader' is not supported: " + std::string(info.reason));
  }

  // Names used in a value expression must be enum values of the state or parameters.
  void check_names(const StateInfo& info, const Expr& e) {
    // Struct members, array elements and vector components of parameters: s.a, t[0].b, v.y.
    if ((e.kind == Expr::Kind::Member || e.kind == Expr::Kind::Index) && eval_element(fx_, e))
      return;
    if (e.kind == Expr::Kind::Name) {
      if (find_state_value(info, e.text) || iequals(e.text, "TRUE") || iequals(e.text, "FALSE"))
        return;
      const Variable* v = fx_.find_variable(e.text);
      if (v && v->type.is_numeric()) return;
      std::string msg = "unknown value '" + e.text + "' for state '" + std::string(info.name) + "'";
      if (!info.values.empty())
        msg += " (expected " + list_state_values(info) + ")";
      else if (v)
        msg += ": '" + e.text + "' is a " + v->type.name + ", not a number";
      diags_.error(e.loc, msg);
      return;
    }
    if (e.kind == Expr::Kind::String || e.kind == Expr::Kind::Compile ||
        e.kind == Expr::Kind::TextureRef || e.kind == Expr::Kind::SamplerState ||
        e.kind == Expr::Kind::Null) {
      diags_.error(e.loc, "state '" + std::string(info.name) + "' expects a value of type " +
                              std::string(value_kind_name(info.kind)) + ", found '" +
                              expr_to_hlsl(e) + "'");
      return;
    }
    if (e.kind == Expr::Kind::Call && !builtin_type(e.text) && !is_state_intrinsic(e.text)) {
      diags_.error(e.loc, "'" + e.text + "' cannot be evaluated in a state value");
      return;
    }
    if (e.kind == Expr::Kind::Binary && e.text == "|" && info.kind == ValueKind::Enum) {
      diags_.error(
          e.loc, "state '" + std::string(info.name) + "' takes one value; '|' combines flags only");
      return;
    }
    for (const auto& c : e.children) check_names(info, *c);
  }

  void scalar_value(const StateInfo& info, const Expr& e) {
    if (info.kind == ValueKind::Color &&
        (e.kind == Expr::Kind::InitList || e.kind == Expr::Kind::Call)) {
      return vector_value(info, e);
    }
    size_t before = diags_.error_count();
    check_names(info, e);
    if (diags_.error_count() != before) return;
    if (info.kind == ValueKind::Enum) {
      if (auto v = eval_number(fx_, e, &info)) {
        bool known = false;
        for (const EnumValue& ev : info.values) known = known || ev.value == uint32_t(int64_t(*v));
        if (!known)
          diags_.error(e.loc, "value " + format(*v) + " is not valid for state '" +
                                  std::string(info.name) + "' (expected " +
                                  list_state_values(info) + ")");
      }
    }
  }

  void vector_value(const StateInfo& info, const Expr& e) {
    if (e.kind == Expr::Kind::Name) {
      const Variable* v = fx_.find_variable(e.text);
      if (!v || !v->type.is_numeric())
        diags_.error(e.loc, "state '" + std::string(info.name) + "' expects a " +
                                std::string(value_kind_name(info.kind)) +
                                " value or parameter, found '" + e.text + "'");
      return;
    }
    if (e.kind == Expr::Kind::InitList || e.kind == Expr::Kind::Call) {
      if (e.kind == Expr::Kind::Call && !builtin_type(e.text) && !is_state_intrinsic(e.text)) {
        diags_.error(e.loc, "'" + e.text + "' cannot be evaluated in a state value");
        return;
      }
      for (const auto& c : e.children)
        if (!eval_number(fx_, *c, nullptr) && c->kind != Expr::Kind::Name)
          diags_.error(c->loc,
                       "expected a number in the value of state '" + std::string(info.name) + "'");
      return;
    }
    // Arithmetic on parameters, their elements and members (LightDiffuse[0] = v1 * v2;
    // LightPosition[0] = g_vLightPos[0];): a vector-valued expression the pass evaluates.
    if (info.kind == ValueKind::Float4 && vector_components(fx_, e)) {
      check_names(info, e);
      return;
    }
    if (!eval_number(fx_, e, nullptr))
      diags_.error(e.loc, "state '" + std::string(info.name) + "' expects a " +
                              std::string(value_kind_name(info.kind)) + ", found '" +
                              expr_to_hlsl(e) + "'");
  }

  void texture_value(const Expr& e, const std::string& state) {
    const Expr* n = &e;
    if (n->kind == Expr::Kind::Null) return;
    if (n->kind == Expr::Kind::TextureRef) n = n->children[0].get();
    if (n->kind == Expr::Kind::Index) n = n->children[0].get();
    if (n->kind != Expr::Kind::Name) {
      diags_.error(e.loc, "state '" + state + "' expects a texture such as <tex>, found '" +
                              expr_to_hlsl(e) + "'");
      return;
    }
    const Variable* v = fx_.find_variable(n->text);
    if (!v)
      diags_.error(n->loc, "unknown texture '" + n->text + "'");
    else if (v->type.base != BaseType::Texture)
      diags_.error(n->loc, "'" + n->text + "' is a " + v->type.name + ", not a texture");
  }

  void shader_value(const StateInfo& info, const Expr& e) {
    Stage want = info.kind == ValueKind::VertexShader ? Stage::Vertex : Stage::Pixel;
    if (info.kind == ValueKind::GeometryShader) return;
    switch (e.kind) {
      case Expr::Kind::Null:
        return;
      case Expr::Kind::Compile:
        if (iequals(e.text, "tx_1_0"))
          return diags_.error(e.loc, "state '" + std::string(info.name) +
                                         "' cannot run a tx_1_0 texture shader: it fills a "
                                         "texture (string function = \"" + e.name +
                                         "\"; on the texture)");
        return compile(e, want);
      case Expr::Kind::Name:
      case Expr::Kind::Index: {
        const Expr& base = e.kind == Expr::Kind::Index ? *e.children[0] : e;
        const Variable* v = base.kind == Expr::Kind::Name ? fx_.find_variable(base.text) : nullptr;
        BaseType bt = want == Stage::Vertex ? BaseType::VertexShader : BaseType::PixelShader;
        if (!v || v->type.base != bt) {
          diags_.error(e.loc, "state '" + std::string(info.name) +
                                  "' expects 'compile <profile> fn(...)', NULL or a " +
                                  (want == Stage::Vertex ? "VertexShader" : "PixelShader") +
                                  " variable, found '" + expr_to_hlsl(e) + "'");
          return;
        }
        if (e.kind == Expr::Kind::Index) {
          if (v->array_dims.empty()) diags_.error(e.loc, "'" + v->name + "' is not an array");
          check_names_in_index(*e.children[1]);
        }
        return;
      }
      default:
        diags_.error(e.loc, "state '" + std::string(info.name) +
                                "' expects 'compile <profile> fn(...)' or NULL, found '" +
                                expr_to_hlsl(e) + "'");
    }
  }

  void check_names_in_index(const Expr& e) {
    if (e.kind == Expr::Kind::Name && !fx_.find_variable(e.text))
      diags_.error(e.loc, "unknown name '" + e.text + "' in the shader index");
    for (const auto& c : e.children) check_names_in_index(*c);
  }

  void shader_variable(const Variable& v) {
    Stage want = v.type.base == BaseType::VertexShader ? Stage::Vertex : Stage::Pixel;
    const Expr& e = *v.initializer;
    if (e.kind == Expr::Kind::Compile) return compile(e, want);
    if (e.kind == Expr::Kind::InitList) {
      if (!v.array_dims.empty() && v.array_dims[0] && e.children.size() != v.array_dims[0])
        diags_.error(e.loc, "'" + v.name + "' has " + std::to_string(v.array_dims[0]) +
                                " elements but " + std::to_string(e.children.size()) +
                                " initializers");
      for (const auto& c : e.children) {
        if (c->kind == Expr::Kind::Compile)
          compile(*c, want);
        else if (c->kind != Expr::Kind::Null)
          diags_.error(c->loc, "expected 'compile <profile> fn(...)' in the shader array");
      }
      return;
    }
    if (e.kind != Expr::Kind::Null) diags_.error(e.loc, "expected 'compile <profile> fn(...)'");
  }

  void compile(const Expr& e, Stage want) {
    // tx_1_0 compiles a texture shader (D3DXFillTextureTX's function), which the host runs to
    // fill a texture, not a pass: only its function is checked.
    if (!iequals(e.text, "tx_1_0")) {
      auto profile = parse_profile(e.text);
      if (!profile) {
        diags_.error(e.loc, "unknown shader profile '" + e.text +
                                "' (expected vs_1_1..vs_3_0, ps_1_1..ps_3_0, tx_1_0, or a D3D10 "
                                "profile)");
        return;
      }
      if (profile->stage != want) {
        diags_.error(e.loc, "profile '" + e.text + "' compiles a " +
                                (profile->stage == Stage::Vertex ? "vertex" : "pixel") +
                                " shader, but this state takes a " +
                                (want == Stage::Vertex ? "vertex" : "pixel") + " shader");
        return;
      }
    }
    std::vector<const Function*> fns = fx_.find_functions(e.name);
    const Function* def = nullptr;
    for (const Function* f : fns)
      if (f->is_definition) def = f;
    if (!def) {
      diags_.error(e.name_loc, fns.empty()
                                   ? "unknown function '" + e.name + "' in compile"
                                   : "function '" + e.name + "' is declared but never defined");
      return;
    }
    size_t uniforms = def->uniform_param_count();
    size_t required = 0;
    for (const Param& p : def->params)
      if (p.is_uniform() && !p.has_default) ++required;
    if (e.children.size() > uniforms || e.children.size() < required) {
      diags_.error(e.name_loc, "'" + e.name + "' takes " +
                                   (required == uniforms ? std::to_string(uniforms)
                                                         : std::to_string(required) + " to " +
                                                               std::to_string(uniforms)) +
                                   " uniform argument" + (uniforms == 1 ? "" : "s") +
                                   ", but compile passes " + std::to_string(e.children.size()));
    }
    for (const auto& arg : e.children) compile_arg(*arg);
  }

  void compile_arg(const Expr& e) {
    if (e.kind == Expr::Kind::Name && !fx_.find_variable(e.text))
      diags_.error(e.loc, "unknown name '" + e.text + "' in a compile argument");
    if (e.kind == Expr::Kind::Call) {
      for (const auto& c : e.children) compile_arg(*c);
      return;
    }
    if (e.kind == Expr::Kind::Member) return compile_arg(*e.children[0]);
    for (const auto& c : e.children) compile_arg(*c);
  }

  const Effect& fx_;
  Diagnostics& diags_;
};

}  // namespace

bool validate_effect(const Effect& effect, Diagnostics& diags) {
  size_t before = diags.error_count();
  Validator(effect, diags).run();
  return diags.error_count() == before;
}

namespace {

// A value's type and how many array dimensions are left to index.
struct Shape {
  Type type;
  size_t array_depth = 0;
};

Shape scalar_shape() {
  Shape s;
  s.type.base = BaseType::Float;
  return s;
}

// The wider of two operands (a scalar widens to the other's vector); of two vectors of different
// sizes the smaller, as fxc truncates the other (with a warning); nullopt for arrays and matrices.
std::optional<Shape> wider(const std::optional<Shape>& a, const std::optional<Shape>& b) {
  if (!a || !b || a->array_depth || b->array_depth) return std::nullopt;
  if (a->type.is_matrix || b->type.is_matrix) return std::nullopt;
  if (a->type.cols == 1) return b;
  if (b->type.cols == 1) return a;
  return a->type.cols <= b->type.cols ? a : b;
}

std::optional<Shape> shape_of(const Effect& fx, const Expr& e, int depth) {
  if (depth > 32) return std::nullopt;
  auto child = [&](size_t i) { return shape_of(fx, *e.children[i], depth + 1); };
  switch (e.kind) {
    case Expr::Kind::Int:
    case Expr::Kind::Float:
    case Expr::Kind::Bool:
      return scalar_shape();
    case Expr::Kind::TextureRef:
      return e.children.empty() ? std::nullopt : child(0);
    case Expr::Kind::Name: {
      if (iequals(e.text, "TRUE") || iequals(e.text, "FALSE")) return scalar_shape();
      const Variable* v = fx.find_variable(e.text);
      if (!v) return std::nullopt;
      return Shape{v->type, v->array_dims.size()};
    }
    case Expr::Kind::Index: {
      auto s = child(0);
      if (!s) return std::nullopt;
      if (s->array_depth) {
        --s->array_depth;
        return s;
      }
      if (!s->type.is_numeric()) return std::nullopt;
      if (s->type.is_matrix) {
        s->type.is_matrix = false;
        s->type.rows = 1;  // a row
        return s;
      }
      return s->type.cols > 1 ? std::optional<Shape>(scalar_shape()) : std::nullopt;
    }
    case Expr::Kind::Member: {
      auto s = child(0);
      if (!s || s->array_depth) return std::nullopt;
      if (s->type.base == BaseType::Struct) {
        const Struct* st = fx.find_struct(s->type.name);
        if (!st) return std::nullopt;
        for (const StructMember& m : st->members)
          if (m.name == e.text) return Shape{m.type, m.array_dims.size()};
        return std::nullopt;
      }
      if (!s->type.is_numeric()) return std::nullopt;
      // A swizzle: .xyz / .rgba, or matrix elements ._m00_m11 / ._11_22.
      uint32_t n = 0;
      if (s->type.is_matrix) {
        size_t part = e.text.size() > 1 && e.text[1] == 'm' ? 4 : 3;
        if (e.text.empty() || e.text.size() % part) return std::nullopt;
        n = uint32_t(e.text.size() / part);
      } else {
        if (e.text.find_first_not_of("xyzwrgba") != std::string::npos) return std::nullopt;
        n = uint32_t(e.text.size());
      }
      if (n < 1 || n > 4) return std::nullopt;
      Shape r = scalar_shape();
      r.type.cols = n;
      return r;
    }
    case Expr::Kind::Unary:
      return child(0);
    case Expr::Kind::Binary:
      return wider(child(0), child(1));
    case Expr::Kind::Ternary:
      return wider(child(1), child(2));
    case Expr::Kind::Call: {
      // float3(...) and (float3)x alike.
      if (auto t = builtin_type(e.text); t && t->is_numeric()) return Shape{*t, 0};
      static const std::set<std::string> kScalarResult = {"dot", "length", "distance",
                                                          "determinant"};
      if (kScalarResult.count(e.text)) return scalar_shape();
      if (e.text == "cross") {
        Shape r = scalar_shape();
        r.type.cols = 3;
        return r;
      }
      if (!is_state_intrinsic(e.text) && e.text != "normalize" && e.text != "saturate")
        return std::nullopt;
      std::optional<Shape> r = scalar_shape();
      for (size_t i = 0; i < e.children.size() && r; ++i) r = wider(r, child(i));
      return r;
    }
    default:
      return std::nullopt;
  }
}

}  // namespace

std::optional<uint32_t> vector_components(const Effect& effect, const Expr& e) {
  auto s = shape_of(effect, e, 0);
  if (!s || s->array_depth || s->type.is_matrix || !s->type.is_numeric()) return std::nullopt;
  return s->type.cols;
}

}  // namespace fx
