// The D3D9 effect state table: every render, sampler, texture-stage, shader and fixed-function
// state an effect pass or sampler_state block can assign, with its value type, its enum values
// (matched case-insensitively, written without the D3D prefix as effect files do, the prefixed
// spelling accepted too) and fx9's decision for it:
//   Implemented - reaches GL (the runtime's D3D9 -> GL decode maps it),
//   Ignored     - accepted and inert once both shaders are bound (the reason says why),
//   Rejected    - no faithful GL emulation; an error unless it is given its D3D9 default.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace fx {

enum class StateClass {
  Render,
  Sampler,
  Shader,
  Texture,
  SamplerBinding,
  TextureStage,
  Transform,
  Light,
  Material,
  ClipPlane,
  ShaderConstant,
  Other
};
enum class ValueKind {
  Bool,
  Dword,
  Float,
  Enum,
  Flags,
  Color,
  Float4,
  Matrix,
  VertexShader,
  PixelShader,
  GeometryShader,
  Texture,
  Sampler
};
enum class Support { Implemented, Ignored, Rejected };

struct EnumValue {
  std::string_view name;
  uint32_t value;
};

struct StateInfo {
  std::string_view name;  // as effect files spell it
  StateClass cls;
  ValueKind kind;
  uint32_t d3d_id;  // D3DRENDERSTATETYPE, D3DSAMPLERSTATETYPE, D3DTEXTURESTAGESTATETYPE, ...
  std::span<const EnumValue> values;  // Enum and Flags kinds
  std::string_view prefix;            // D3D enum prefix, e.g. "D3DBLEND_"
  Support support;
  std::string_view reason;  // why Ignored or Rejected
  uint32_t index_limit;     // 0: not indexable; else indices 0..index_limit-1 are valid
  uint32_t default_value;   // D3D9's default (dword or float bits)
};

// Sampler-state ids of the D3D10 spellings that have no D3DSAMPLERSTATETYPE.
constexpr uint32_t kD3D10FilterState = 100;     // D3D10_FILTER: Min, Mag and MipFilter at once
constexpr uint32_t kComparisonFuncState = 101;  // SamplerComparisonState's D3DCMPFUNC

// d3d_id of the ShaderConstant states: the register count (0..4, 0 = the value's own size) in
// the low bits, plus the stage and register file.
constexpr uint32_t kShaderConstantCountMask = 0x7;
constexpr uint32_t kShaderConstantPixel = 0x100;
constexpr uint32_t kShaderConstantInt = 0x200;
constexpr uint32_t kShaderConstantBool = 0x400;

std::span<const StateInfo> render_states();
std::span<const StateInfo> sampler_states();
// States valid in a pass: render states, sampler states (indexed by sampler stage), shaders,
// textures, texture-stage, transform, light, material, clip planes, shader constants.
const StateInfo* find_pass_state(std::string_view name);
// States valid inside sampler_state { ... } (Texture plus the sampler states).
const StateInfo* find_sampler_state(std::string_view name);
// An enum or flag value of `state` by name (prefix optional, case-insensitive).
std::optional<uint32_t> find_state_value(const StateInfo& state, std::string_view name);
// "NONE, CW or CCW" for messages.
std::string list_state_values(const StateInfo& state);
// The closest known state name to `name` within a small edit distance, or "".
std::string suggest_state(std::string_view name, bool sampler_block);

std::string_view support_name(Support s);
std::string_view value_kind_name(ValueKind k);

// Whether a state's value selects fixed-function code (ColorOp, LightType, FogEnable, ...)
// rather than feeding a uniform: a pass whose such state reads a parameter is translated
// again when the parameter's value changes.
bool selects_fixed_function_code(std::string_view state);

}  // namespace fx
