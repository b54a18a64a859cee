#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include "fx/ast.h"

namespace fx {

Expr::Expr() = default;
Expr::~Expr() = default;
Expr::Expr(Expr&&) noexcept = default;
Expr& Expr::operator=(Expr&&) noexcept = default;
StateAssignment::StateAssignment() = default;
StateAssignment::~StateAssignment() = default;
StateAssignment::StateAssignment(StateAssignment&&) noexcept = default;
StateAssignment& StateAssignment::operator=(StateAssignment&&) noexcept = default;

std::unique_ptr<Expr> Expr::clone() const {
  auto e = std::make_unique<Expr>();
  e->kind = kind;
  e->text = text;
  e->name = name;
  e->loc = loc;
  e->name_loc = name_loc;
  e->tokens = tokens;
  for (const auto& c : children) e->children.push_back(c->clone());
  for (const auto& s : states) {
    StateAssignment a;
    a.name = s.name;
    a.loc = s.loc;
    a.value_loc = s.value_loc;
    if (s.index) a.index = s.index->clone();
    if (s.value) a.value = s.value->clone();
    e->states.push_back(std::move(a));
  }
  return e;
}

bool Variable::has_storage(const char* s) const {
  return std::find(storage.begin(), storage.end(), s) != storage.end();
}

bool Param::is_uniform() const {
  return std::find(qualifiers.begin(), qualifiers.end(), "uniform") != qualifiers.end();
}
bool Param::is_out() const {
  return std::find_if(qualifiers.begin(), qualifiers.end(), [](const std::string& q) {
           return q == "out" || q == "inout";
         }) != qualifiers.end();
}
bool Param::is_in() const {
  return !is_out() || std::find(qualifiers.begin(), qualifiers.end(), "inout") != qualifiers.end();
}

size_t Function::uniform_param_count() const {
  return size_t(
      std::count_if(params.begin(), params.end(), [](const Param& p) { return p.is_uniform(); }));
}

const Variable* Effect::find_variable(const std::string& name) const {
  for (const Variable& v : variables)
    if (v.name == name) return &v;
  return nullptr;
}
const Struct* Effect::find_struct(const std::string& name) const {
  for (const Struct& s : structs)
    if (s.name == name) return &s;
  return nullptr;
}
std::vector<const Function*> Effect::find_functions(const std::string& name) const {
  std::vector<const Function*> out;
  for (const Function& f : functions)
    if (f.name == name) out.push_back(&f);
  return out;
}
const Technique* Effect::find_technique(const std::string& name) const {
  for (const Technique& t : techniques)
    if (t.name == name) return &t;
  return nullptr;
}

const Expr* sampler_state_of(const Variable& sampler, uint32_t element) {
  const Expr* init = sampler.initializer.get();
  if (!init) return nullptr;
  if (init->kind == Expr::Kind::SamplerState) return element == 0 ? init : nullptr;
  if (init->kind == Expr::Kind::InitList && element < init->children.size() &&
      init->children[element]->kind == Expr::Kind::SamplerState)
    return init->children[element].get();
  return nullptr;
}

uint32_t sampler_state_count(const Variable& sampler) {
  const Expr* init = sampler.initializer.get();
  return init && init->kind == Expr::Kind::InitList
             ? std::max<uint32_t>(1, uint32_t(init->children.size()))
             : 1;
}

const Expr* sampler_texture(const Variable& sampler, uint32_t element) {
  const Expr* state = sampler_state_of(sampler, element);
  if (!state) return nullptr;
  const Expr* found = nullptr;
  for (const StateAssignment& s : state->states) {
    if (!iequals(s.name, "Texture") || !s.value) continue;
    const Expr* e = s.value.get();
    if (e->kind == Expr::Kind::TextureRef) e = e->children[0].get();
    found = e->kind == Expr::Kind::Name || e->kind == Expr::Kind::Index ? e : nullptr;
  }
  return found;
}

const Expr* pass_stage_texture(const Effect& effect, const Pass& pass, uint32_t stage) {
  const Expr* found = nullptr;
  for (const StateAssignment& s : pass.states) {
    bool texture = iequals(s.name, "Texture");
    if ((!texture && !iequals(s.name, "Sampler")) || !s.value) continue;
    uint32_t index = 0;
    if (s.index) {
      if (s.index->kind != Expr::Kind::Int) continue;
      index = parse_bounded_uint(s.index->text, 15, 0).value_or(99);
    }
    if (index != stage) continue;
    const Expr* e = s.value.get();
    while (e->kind == Expr::Kind::TextureRef) e = e->children[0].get();
    if (!texture) {
      const Variable* v = e->kind == Expr::Kind::Name ? effect.find_variable(e->text) : nullptr;
      e = v && v->type.base == BaseType::Sampler ? sampler_texture(*v) : nullptr;
    }
    found = e && (e->kind == Expr::Kind::Name || e->kind == Expr::Kind::Index) ? e : nullptr;
  }
  return found;
}

const char* texture_dim_suffix(TextureDim dim) {
  switch (dim) {
    case TextureDim::Tex1D:
      return "1D";
    case TextureDim::Tex3D:
      return "3D";
    case TextureDim::Cube:
      return "CUBE";
    default:
      return "2D";
  }
}

std::optional<Type> builtin_type(const std::string& name) {
  Type t;
  t.name = name;
  static const std::map<std::string, BaseType> kScalars = {
      {"bool", BaseType::Bool},       {"int", BaseType::Int},         {"uint", BaseType::Uint},
      {"dword", BaseType::Uint},      {"DWORD", BaseType::Uint},      {"half", BaseType::Half},
      {"float", BaseType::Float},     {"double", BaseType::Double},   {"fixed", BaseType::Half},
      {"min16float", BaseType::Half}, {"min10float", BaseType::Half}, {"min16int", BaseType::Int},
      {"min12int", BaseType::Int},    {"min16uint", BaseType::Uint},  {"FLOAT", BaseType::Float},
      {"INT", BaseType::Int},         {"BOOL", BaseType::Bool}};
  for (const auto& [prefix, base] : kScalars) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    std::string rest = name.substr(prefix.size());
    auto digit = [](char c) { return c >= '1' && c <= '4'; };
    t.base = base;
    if (rest.empty()) return t;
    if (rest.size() == 1 && digit(rest[0])) {
      t.cols = uint32_t(rest[0] - '0');
      return t;
    }
    if (rest.size() == 3 && digit(rest[0]) && rest[1] == 'x' && digit(rest[2])) {
      t.is_matrix = true;
      t.rows = uint32_t(rest[0] - '0');
      t.cols = uint32_t(rest[2] - '0');
      return t;
    }
  }
  // HLSL's template-less spellings: matrix is float4x4, vector is float4.
  if (name == "matrix") {
    t.base = BaseType::Float;
    t.is_matrix = true;
    t.rows = t.cols = 4;
    return t;
  }
  if (name == "vector") {
    t.base = BaseType::Float;
    t.cols = 4;
    return t;
  }
  // Effect object types: fxc takes them in any case (teXture, Sampler, PIXELSHADER).
  static const std::map<std::string, std::pair<BaseType, TextureDim>> kObjects = {
      {"texture", {BaseType::Texture, TextureDim::Any}},
      {"texture1d", {BaseType::Texture, TextureDim::Tex1D}},
      {"texture2d", {BaseType::Texture, TextureDim::Tex2D}},
      {"texture3d", {BaseType::Texture, TextureDim::Tex3D}},
      {"texturecube", {BaseType::Texture, TextureDim::Cube}},
      {"texture1darray", {BaseType::Texture, TextureDim::Tex2D}},
      {"texture2darray", {BaseType::Texture, TextureDim::Tex3D}},
      {"sampler", {BaseType::Sampler, TextureDim::Any}},
      {"sampler1d", {BaseType::Sampler, TextureDim::Tex1D}},
      {"sampler2d", {BaseType::Sampler, TextureDim::Tex2D}},
      {"sampler3d", {BaseType::Sampler, TextureDim::Tex3D}},
      {"samplercube", {BaseType::Sampler, TextureDim::Cube}},
      {"samplerstate", {BaseType::Sampler, TextureDim::Any}},
      {"sampler_state", {BaseType::Sampler, TextureDim::Any}},
      {"samplercomparisonstate", {BaseType::Sampler, TextureDim::Any}},
      {"string", {BaseType::String, TextureDim::None}},
      {"vertexshader", {BaseType::VertexShader, TextureDim::None}},
      {"pixelshader", {BaseType::PixelShader, TextureDim::None}},
      // ID3DXTextureShader: `TextureShader t = compile tx_1_0 fill();`, run by the host that
      // fills a procedural texture (scene/resources), never by a pass.
      {"textureshader", {BaseType::PixelShader, TextureDim::None}},
  };
  if (name == "void") {
    t.base = BaseType::Void;
    return t;
  }
  std::string lower;
  for (char c : name) lower += char(std::tolower(static_cast<unsigned char>(c)));
  auto it = kObjects.find(lower);
  if (it == kObjects.end()) return std::nullopt;
  t.base = it->second.first;
  t.dim = it->second.second;
  return t;
}

std::string expr_to_hlsl(const Expr& e) {
  auto child = [&](size_t i) { return expr_to_hlsl(*e.children[i]); };
  auto list = [&](size_t from) {
    std::string s;
    for (size_t i = from; i < e.children.size(); ++i) s += (i > from ? ", " : "") + child(i);
    return s;
  };
  switch (e.kind) {
    case Expr::Kind::Int:
    case Expr::Kind::Float:
    case Expr::Kind::Bool:
    case Expr::Kind::Name:
      return e.text;
    case Expr::Kind::String: {
      std::string s = "\"";
      for (char c : e.text) {
        if (c == '"' || c == '\\') s += '\\';
        s += c;
      }
      return s + "\"";
    }
    case Expr::Kind::Unary:
      return e.text + child(0);
    case Expr::Kind::Binary:
      return "(" + child(0) + " " + e.text + " " + child(1) + ")";
    case Expr::Kind::Ternary:
      return "(" + child(0) + " ? " + child(1) + " : " + child(2) + ")";
    case Expr::Kind::Call:
      if (e.name == "cast") return "(" + e.text + ")" + child(0);
      return e.text + "(" + list(0) + ")";
    case Expr::Kind::Index:
      return child(0) + "[" + child(1) + "]";
    case Expr::Kind::Member:
      return child(0) + "." + e.text;
    case Expr::Kind::InitList:
      return "{" + list(0) + "}";
    case Expr::Kind::Compile:
      return "compile " + e.text + " " + e.name + "(" + list(0) + ")";
    case Expr::Kind::TextureRef:
      return "<" + child(0) + ">";
    case Expr::Kind::Null:
      return "NULL";
    case Expr::Kind::SamplerState:
      return "sampler_state { ... }";
    case Expr::Kind::Asm:
      return "asm { ... }";
  }
  return "";
}

std::string spell_tokens(const Effect& effect, TokenRange range) {
  std::string s;
  for (uint32_t i = range.begin; i < range.end && i < effect.tokens.size(); ++i) {
    const Token& t = effect.tokens[i];
    if (i > range.begin && t.space_before) s += ' ';
    s += t.text;
  }
  return s;
}

std::vector<TokenRange> call_arguments(const std::vector<Token>& tokens, uint32_t open,
                                       uint32_t end, uint32_t& close) {
  std::vector<TokenRange> args;
  close = 0;
  int depth = 0;
  uint32_t start = open + 1;
  for (uint32_t j = open; j < end && j < tokens.size(); ++j) {
    const Token& t = tokens[j];
    if (t.is("(") || t.is("[") || t.is("{")) {
      ++depth;
    } else if (t.is(")") || t.is("]") || t.is("}")) {
      if (--depth == 0) {
        if (j > start || !args.empty()) args.push_back({start, j});
        close = j;
        return args;
      }
    } else if (depth == 1 && t.is(",")) {
      args.push_back({start, j});
      start = j + 1;
    }
  }
  return {};
}

std::vector<std::string> identifiers_in(const std::vector<Token>& tokens, TokenRange range) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (uint32_t i = range.begin; i < range.end && i < tokens.size(); ++i)
    if (tokens[i].is_ident() && seen.insert(tokens[i].text).second) out.push_back(tokens[i].text);
  return out;
}

namespace {

std::string dims(const std::vector<uint32_t>& d) {
  std::string s;
  for (uint32_t n : d) s += "[" + (n ? std::to_string(n) : std::string()) + "]";
  return s;
}

void dump_states(std::ostringstream& os, const std::vector<StateAssignment>& states,
                 const std::string& indent);

void dump_annotations(std::ostringstream& os, const std::vector<Annotation>& as,
                      const std::string& indent) {
  for (const Annotation& a : as)
    os << indent << "annotation " << a.type.name << " " << a.name << " = "
       << (a.value ? expr_to_hlsl(*a.value) : "") << "\n";
}

void dump_value(std::ostringstream& os, const Expr& e, const std::string& indent) {
  if (e.kind == Expr::Kind::SamplerState) {
    os << "sampler_state\n";
    dump_states(os, e.states, indent + "  ");
  } else {
    os << expr_to_hlsl(e) << "\n";
  }
}

void dump_states(std::ostringstream& os, const std::vector<StateAssignment>& states,
                 const std::string& indent) {
  for (const StateAssignment& s : states) {
    os << indent << "state " << s.name;
    if (s.index) os << "[" << expr_to_hlsl(*s.index) << "]";
    os << " = ";
    if (s.value)
      dump_value(os, *s.value, indent);
    else
      os << "\n";
  }
}

}  // namespace

std::string dump_ast(const Effect& fx) {
  std::ostringstream os;
  os << "effect\n";
  for (const Item& item : fx.items) {
    switch (item.kind) {
      case Item::Kind::Pragma:
      case Item::Kind::Typedef:
        os << "  " << (item.kind == Item::Kind::Pragma ? "pragma " : "typedef ")
           << spell_tokens(fx, fx.raw_items[item.index]) << "\n";
        break;
      case Item::Kind::Struct: {
        const Struct& s = fx.structs[item.index];
        os << "  struct " << s.name << "\n";
        for (const StructMember& m : s.members) {
          os << "    member ";
          for (const std::string& mod : m.modifiers) os << mod << " ";
          os << m.type.name << " " << m.name << dims(m.array_dims);
          if (!m.semantic.empty()) os << " : " << m.semantic;
          os << "\n";
        }
        break;
      }
      case Item::Kind::Variable: {
        const Variable& v = fx.variables[item.index];
        os << "  variable ";
        for (const std::string& s : v.storage) os << s << " ";
        for (const std::string& s : v.modifiers) os << s << " ";
        os << v.type.name << " " << v.name << dims(v.array_dims);
        if (!v.semantic.empty()) os << " : " << v.semantic;
        if (!v.register_binding.empty()) os << " : register(" << v.register_binding << ")";
        if (!v.cbuffer.empty()) os << " in cbuffer " << v.cbuffer;
        if (v.initializer) {
          os << " = ";
          dump_value(os, *v.initializer, "  ");
        } else {
          os << "\n";
        }
        dump_annotations(os, v.annotations, "    ");
        break;
      }
      case Item::Kind::Function: {
        const Function& f = fx.functions[item.index];
        os << "  function " << f.return_type.name << " " << f.name << "(";
        for (size_t i = 0; i < f.params.size(); ++i) {
          const Param& p = f.params[i];
          if (i) os << ", ";
          for (const std::string& q : p.qualifiers) os << q << " ";
          os << p.type.name << " " << p.name << dims(p.array_dims);
          if (!p.semantic.empty()) os << " : " << p.semantic;
          if (p.has_default) os << " = " << spell_tokens(fx, p.default_tokens);
        }
        os << ")";
        if (!f.return_semantic.empty()) os << " : " << f.return_semantic;
        os << (f.is_definition ? "" : " (prototype)") << "\n";
        break;
      }
      case Item::Kind::Technique: {
        const Technique& t = fx.techniques[item.index];
        os << "  technique " << (t.name.empty() ? "<unnamed>" : t.name) << "\n";
        dump_annotations(os, t.annotations, "    ");
        for (const Pass& p : t.passes) {
          os << "    pass " << (p.name.empty() ? "<unnamed>" : p.name) << "\n";
          dump_annotations(os, p.annotations, "      ");
          dump_states(os, p.states, "      ");
        }
        break;
      }
    }
  }
  return os.str();
}

}  // namespace fx
