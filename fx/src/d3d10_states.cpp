#include "d3d10_states.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <span>

#include "fx/states.h"
#include "fx/token.h"
#include "fx/validate.h"

namespace fx {

namespace {

using E = EnumValue;

// The D3D10 enums as effect files spell them (D3D10_ prefixes dropped), with the numbers of the
// D3D9 enums they map to: those numbers coincide for comparison, stencil and blend operations.
// clang-format off
constexpr E kBool10[] = {{"FALSE", 0}, {"TRUE", 1}};
constexpr E kFill10[] = {{"WIREFRAME", 2}, {"SOLID", 3}};
constexpr E kCull10[] = {{"NONE", 1}, {"FRONT", 2}, {"BACK", 3}};
constexpr E kWriteMask10[] = {{"ZERO", 0}, {"ALL", 1}};
constexpr E kCmp10[] = {{"NEVER", 1}, {"LESS", 2}, {"EQUAL", 3}, {"LESS_EQUAL", 4}, {"GREATER", 5},
                        {"NOT_EQUAL", 6}, {"GREATER_EQUAL", 7}, {"ALWAYS", 8}};
constexpr E kStencilOp10[] = {{"KEEP", 1}, {"ZERO", 2}, {"REPLACE", 3}, {"INCR_SAT", 4},
                              {"DECR_SAT", 5}, {"INVERT", 6}, {"INCR", 7}, {"DECR", 8}};
constexpr E kBlend10[] = {{"ZERO", 1}, {"ONE", 2}, {"SRC_COLOR", 3}, {"INV_SRC_COLOR", 4},
                          {"SRC_ALPHA", 5}, {"INV_SRC_ALPHA", 6}, {"DEST_ALPHA", 7},
                          {"INV_DEST_ALPHA", 8}, {"DEST_COLOR", 9}, {"INV_DEST_COLOR", 10},
                          {"SRC_ALPHA_SAT", 11}, {"BLEND_FACTOR", 14}, {"INV_BLEND_FACTOR", 15},
                          {"SRC1_COLOR", 16}, {"INV_SRC1_COLOR", 17}};
constexpr E kBlendOp10[] = {{"ADD", 1}, {"SUBTRACT", 2}, {"REV_SUBTRACT", 3}, {"MIN", 4},
                            {"MAX", 5}};

struct Field {
  std::string_view name;
  std::span<const E> values;  // empty: a number
  double default_value;       // D3D10's
  uint32_t indices;           // 0: not indexed; else [0, indices)
  bool mapped;                // false: D3D10 only, ignored with a warning when not the default
};

constexpr Field kRasterizerFields[] = {
    {"FillMode", kFill10, 3, 0, true}, {"CullMode", kCull10, 3, 0, true},
    {"FrontCounterClockwise", kBool10, 0, 0, true}, {"DepthBias", {}, 0, 0, true},
    {"DepthBiasClamp", {}, 0, 0, false}, {"SlopeScaledDepthBias", {}, 0, 0, true},
    {"DepthClipEnable", kBool10, 1, 0, false}, {"ScissorEnable", kBool10, 0, 0, true},
    {"MultisampleEnable", kBool10, 0, 0, true}, {"AntialiasedLineEnable", kBool10, 0, 0, true}};
constexpr Field kDepthStencilFields[] = {
    {"DepthEnable", kBool10, 1, 0, true}, {"DepthWriteMask", kWriteMask10, 1, 0, true},
    {"DepthFunc", kCmp10, 2, 0, true}, {"StencilEnable", kBool10, 0, 0, true},
    {"StencilReadMask", {}, 255, 0, true}, {"StencilWriteMask", {}, 255, 0, true},
    {"FrontFaceStencilFail", kStencilOp10, 1, 0, true},
    {"FrontFaceStencilDepthFail", kStencilOp10, 1, 0, true},
    {"FrontFaceStencilPass", kStencilOp10, 1, 0, true},
    {"FrontFaceStencilFunc", kCmp10, 8, 0, true},
    {"BackFaceStencilFail", kStencilOp10, 1, 0, true},
    {"BackFaceStencilDepthFail", kStencilOp10, 1, 0, true},
    {"BackFaceStencilPass", kStencilOp10, 1, 0, true},
    {"BackFaceStencilFunc", kCmp10, 8, 0, true}};
constexpr Field kBlendFields[] = {
    {"AlphaToCoverageEnable", kBool10, 0, 0, false}, {"BlendEnable", kBool10, 0, 8, true},
    {"SrcBlend", kBlend10, 2, 0, true}, {"DestBlend", kBlend10, 1, 0, true},
    {"BlendOp", kBlendOp10, 1, 0, true}, {"SrcBlendAlpha", kBlend10, 2, 0, true},
    {"DestBlendAlpha", kBlend10, 1, 0, true}, {"BlendOpAlpha", kBlendOp10, 1, 0, true},
    {"RenderTargetWriteMask", {}, 15, 8, true}};
// clang-format on

const char* kind_name(StateObject::Kind k) {
  switch (k) {
    case StateObject::Kind::Rasterizer:
      return "RasterizerState";
    case StateObject::Kind::DepthStencil:
      return "DepthStencilState";
    case StateObject::Kind::Blend:
      return "BlendState";
  }
  return "";
}

std::span<const Field> fields_of(StateObject::Kind k) {
  switch (k) {
    case StateObject::Kind::Rasterizer:
      return kRasterizerFields;
    case StateObject::Kind::DepthStencil:
      return kDepthStencilFields;
    case StateObject::Kind::Blend:
      return kBlendFields;
  }
  return {};
}

// An object's fields as set, by "Name" or "Name[i]" (canonical spelling); defaults otherwise.
class FieldValues {
 public:
  FieldValues(const Effect& fx, StateObject::Kind kind, Diagnostics& diags)
      : fx_(fx), kind_(kind), diags_(diags) {}

  void set_all(const StateObject& o) {
    for (const StateAssignment& s : o.states) set(s);
  }

  bool has(std::string_view name, uint32_t index) const { return values_.count(key(name, index)); }

  double get(std::string_view name, uint32_t index = 0) const {
    auto it = values_.find(key(name, index));
    if (it != values_.end()) return it->second;
    for (const Field& f : fields_of(kind_))
      if (f.name == name) return f.default_value;
    return 0;
  }

 private:
  static std::string key(std::string_view name, uint32_t index) {
    return std::string(name) + "[" + std::to_string(index) + "]";
  }

  void set(const StateAssignment& s) {
    const Field* field = nullptr;
    for (const Field& f : fields_of(kind_))
      if (iequals(f.name, s.name)) field = &f;
    if (!field) {
      diags_.error(s.loc, "unknown " + std::string(kind_name(kind_)) + " field '" + s.name + "'");
      return;
    }
    uint32_t index = 0;
    if (s.index) {
      auto ix = eval_number(fx_, *s.index, nullptr);
      if (field->indices == 0) {
        diags_.error(s.index->loc, "field '" + std::string(field->name) + "' takes no index");
        return;
      }
      if (!ix || *ix < 0 || *ix >= field->indices || *ix != std::floor(*ix)) {
        diags_.error(s.index->loc, "the index of '" + std::string(field->name) +
                                       "' must be a constant in 0.." +
                                       std::to_string(field->indices - 1));
        return;
      }
      index = uint32_t(*ix);
    }
    std::optional<double> v;
    if (s.value->kind == Expr::Kind::Name)
      for (const E& e : field->values)
        if (iequals(e.name, s.value->text)) v = double(e.value);
    if (!v) v = eval_number(fx_, *s.value, nullptr);
    if (!v || (!field->values.empty() &&
               std::none_of(field->values.begin(), field->values.end(),
                            [&](const E& e) { return double(e.value) == *v; }))) {
      std::string expected;
      for (const E& e : field->values)
        expected += (expected.empty() ? "" : ", ") + std::string(e.name);
      diags_.error(s.value->loc, "invalid value '" + expr_to_hlsl(*s.value) + "' for " +
                                     kind_name(kind_) + " field '" + std::string(field->name) +
                                     "'" +
                                     (expected.empty() ? "" : " (expected " + expected + ")"));
      return;
    }
    if (!field->mapped && *v != field->default_value)
      diags_.warning(
          s.loc, "'" + std::string(field->name) + "' has no Direct3D 9 equivalent and is ignored");
    values_[key(field->name, index)] = *v;
  }

  const Effect& fx_;
  StateObject::Kind kind_;
  Diagnostics& diags_;
  std::map<std::string, double> values_;
};

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// One D3D9 state assignment, located at the Set*State call that produced it.
StateAssignment make_state(const StateAssignment& call, std::string name, double value,
                           bool is_float) {
  StateAssignment s;
  s.name = std::move(name);
  s.loc = call.loc;
  s.value_loc = call.value_loc;
  s.value = std::make_unique<Expr>();
  s.value->kind = is_float ? Expr::Kind::Float : Expr::Kind::Int;
  s.value->text = is_float ? format_number(value) : std::to_string(int64_t(value));
  if (!is_float && value < 0) s.value->text = std::to_string(uint32_t(int64_t(value)));
  s.value->loc = call.value_loc;
  return s;
}

void emit_rasterizer(const FieldValues& f, const StateAssignment& call,
                     std::vector<StateAssignment>& out) {
  auto add = [&](const char* n, double v, bool is_float = false) {
    out.push_back(make_state(call, n, v, is_float));
  };
  double cull = f.get("CullMode");
  bool front_ccw = f.get("FrontCounterClockwise") != 0;
  // D3D9 culls by winding: CW (2) or CCW (3). Front faces are clockwise unless
  // FrontCounterClockwise, so culling FRONT culls CW faces then.
  add("FillMode", f.get("FillMode"));
  add("CullMode", cull == 1 ? 1 : ((cull == 2) != front_ccw ? 2 : 3));
  add("DepthBias", f.get("DepthBias") / 16777216.0, true);
  add("SlopeScaleDepthBias", f.get("SlopeScaledDepthBias"), true);
  add("ScissorTestEnable", f.get("ScissorEnable"));
  add("MultiSampleAntialias", f.get("MultisampleEnable"));
  add("AntialiasedLineEnable", f.get("AntialiasedLineEnable"));
}

void emit_depth_stencil(const FieldValues& f, const StateAssignment& call,
                        std::vector<StateAssignment>& out, const Effect& fx) {
  auto add = [&](const char* n, double v) { out.push_back(make_state(call, n, v, false)); };
  add("ZEnable", f.get("DepthEnable"));
  add("ZWriteEnable", f.get("DepthWriteMask"));
  add("ZFunc", f.get("DepthFunc"));
  add("StencilEnable", f.get("StencilEnable"));
  add("StencilMask", f.get("StencilReadMask"));
  add("StencilWriteMask", f.get("StencilWriteMask"));
  add("StencilFail", f.get("FrontFaceStencilFail"));
  add("StencilZFail", f.get("FrontFaceStencilDepthFail"));
  add("StencilPass", f.get("FrontFaceStencilPass"));
  add("StencilFunc", f.get("FrontFaceStencilFunc"));
  // D3D10 stencil is always two-sided.
  add("TwoSidedStencilMode", f.get("StencilEnable"));
  add("CCW_StencilFail", f.get("BackFaceStencilFail"));
  add("CCW_StencilZFail", f.get("BackFaceStencilDepthFail"));
  add("CCW_StencilPass", f.get("BackFaceStencilPass"));
  add("CCW_StencilFunc", f.get("BackFaceStencilFunc"));
  const Expr& args = *call.value;
  if (args.children.size() > 1) {
    if (auto ref = eval_number(fx, *args.children[1], nullptr)) add("StencilRef", *ref);
  }
}

void emit_blend(const FieldValues& f, const StateAssignment& call,
                std::vector<StateAssignment>& out, const Effect& fx, Diagnostics& diags) {
  auto add = [&](const char* n, double v) { out.push_back(make_state(call, n, v, false)); };
  add("AlphaBlendEnable", f.get("BlendEnable", 0));
  for (uint32_t i = 1; i < 8; ++i)
    if (f.has("BlendEnable", i) && f.get("BlendEnable", i) != f.get("BlendEnable", 0)) {
      diags.warning(call.loc,
                    "BlendEnable differs between render targets; Direct3D 9 blends "
                    "every target as target 0");
      break;
    }
  add("SrcBlend", f.get("SrcBlend"));
  add("DestBlend", f.get("DestBlend"));
  add("BlendOp", f.get("BlendOp"));
  // D3D10 always blends alpha with its own factors.
  add("SeparateAlphaBlendEnable", 1);
  add("SrcBlendAlpha", f.get("SrcBlendAlpha"));
  add("DestBlendAlpha", f.get("DestBlendAlpha"));
  add("BlendOpAlpha", f.get("BlendOpAlpha"));
  const char* kWriteEnable[] = {"ColorWriteEnable", "ColorWriteEnable1", "ColorWriteEnable2",
                                "ColorWriteEnable3"};
  for (uint32_t i = 0; i < 4; ++i) add(kWriteEnable[i], f.get("RenderTargetWriteMask", i));
  // SetBlendState(b, float4(r, g, b, a), sample_mask): the factor as a D3DCOLOR.
  const Expr& args = *call.value;
  if (args.children.size() > 1) {
    const Expr& factor = *args.children[1];
    if (factor.kind == Expr::Kind::Call || factor.kind == Expr::Kind::InitList) {
      uint32_t color = 0;
      const int shift[4] = {16, 8, 0, 24};
      for (size_t i = 0; i < 4 && i < factor.children.size(); ++i) {
        double v = eval_number(fx, *factor.children[i], nullptr).value_or(0.0);
        color |= uint32_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)) << shift[i];
      }
      add("BlendFactor", double(color));
    }
  }
}

std::optional<StateObject::Kind> call_kind(const std::string& name) {
  if (iequals(name, "SetRasterizerState")) return StateObject::Kind::Rasterizer;
  if (iequals(name, "SetDepthStencilState")) return StateObject::Kind::DepthStencil;
  if (iequals(name, "SetBlendState")) return StateObject::Kind::Blend;
  return std::nullopt;
}

}  // namespace

void lower_state_objects(Effect& effect, Diagnostics& diags) {
  // Each object is read once, its errors reported where it is declared; passes use the values.
  std::vector<FieldValues> objects;
  for (const StateObject& o : effect.state_objects) {
    objects.emplace_back(effect, o.kind, diags);
    objects.back().set_all(o);
  }
  for (Technique& t : effect.techniques)
    for (Pass& p : t.passes) {
      std::vector<StateAssignment> states;
      for (StateAssignment& s : p.states) {
        auto kind = call_kind(s.name);
        if (!kind || !s.value || s.value->kind != Expr::Kind::Call) {
          states.push_back(std::move(s));
          continue;
        }
        const Expr& args = *s.value;
        const FieldValues defaults(effect, *kind, diags);  // NULL: D3D10's defaults
        const FieldValues* values = &defaults;
        const Expr* object = args.children.empty() ? nullptr : args.children[0].get();
        if (object && object->kind == Expr::Kind::Name) {
          const StateObject* found = nullptr;
          for (size_t i = 0; i < effect.state_objects.size(); ++i)
            if (effect.state_objects[i].name == object->text) {
              found = &effect.state_objects[i];
              values = &objects[i];
            }
          if (!found) {
            diags.error(object->loc,
                        "unknown " + std::string(kind_name(*kind)) + " '" + object->text + "'");
            continue;
          }
          if (found->kind != *kind) {
            diags.error(object->loc, "'" + object->text + "' is a " + kind_name(found->kind) +
                                         ", not a " + kind_name(*kind));
            continue;
          }
        } else if (object && object->kind != Expr::Kind::Null &&
                   !(object->kind == Expr::Kind::Int && object->text == "0")) {
          diags.error(object->loc, std::string(s.name) + " expects a " + kind_name(*kind) +
                                       " or NULL, found '" + expr_to_hlsl(*object) + "'");
          continue;
        }
        switch (*kind) {
          case StateObject::Kind::Rasterizer:
            emit_rasterizer(*values, s, states);
            break;
          case StateObject::Kind::DepthStencil:
            emit_depth_stencil(*values, s, states, effect);
            break;
          case StateObject::Kind::Blend:
            emit_blend(*values, s, states, effect, diags);
            break;
        }
      }
      p.states = std::move(states);
    }
}

}  // namespace fx
