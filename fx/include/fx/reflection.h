// What a translated pass exposes to the host: uniform block layout, samplers and their texture
// units, vertex inputs by semantic, varyings by semantic. Everything the runtime needs to bind
// parameters without parsing GLSL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace fx {

// Uniforms "fx9_size_<texture>" carry (width, height, depth, mip levels) of the texture bound to
// the parameter <texture>; D3D10-style GetDimensions and Load read them. The runtime fills them.
constexpr const char* kTextureSizePrefix = "fx9_size_";

enum class ScalarKind { Float, Int, Uint, Bool, Struct };

struct UniformField {
  std::string name;  // effect parameter (or struct member) name
  ScalarKind scalar = ScalarKind::Float;
  uint32_t rows = 1, cols = 1;  // vector: rows 1; GLSL matrices: columns x rows as HLSL wrote them
  bool is_matrix = false;
  uint32_t offset = 0;      // bytes from the block start
  uint32_t size = 0;        // bytes the declared member occupies
  uint32_t array_size = 0;  // 0: not an array
  uint32_t array_stride = 0;
  uint32_t matrix_stride = 0;
  bool row_major = false;  // GL block layout: true when rows are contiguous (HLSL column_major)
  bool internal =
      false;  // fx9's own (fx9_RenderTargetSize, fx9_AlphaTest), not an effect parameter
  std::vector<UniformField> members;  // structs
};

struct UniformBlock {
  std::string name;      // fx9_VSGlobals / fx9_PSGlobals
  uint32_t binding = 0;  // GL uniform-buffer binding point
  uint32_t size = 0;     // bytes
  std::vector<UniformField> fields;
};

struct SamplerBinding {
  std::string name;       // the effect's sampler name
  std::string glsl_type;  // sampler2D, samplerCube, ...
  uint32_t unit = 0;      // GL texture unit
  uint32_t array_size = 0;
};

struct StageInput {      // vertex attributes
  std::string semantic;  // POSITION0, TEXCOORD0, ...
  std::string glsl_name;
  uint32_t location = 0;
  uint32_t components = 4;
};

struct Varying {
  std::string semantic;
  std::string glsl_name;
};

struct StageReflection {
  bool has_globals = false;
  UniformBlock globals;
  std::vector<SamplerBinding> samplers;
  std::vector<StageInput> inputs;       // vertex stage: attributes
  std::vector<Varying> varyings_in;     // pixel stage
  std::vector<Varying> varyings_out;    // vertex stage
  std::vector<uint32_t> color_outputs;  // pixel stage: COLORn indices written
  bool writes_depth = false;
};

void to_json(nlohmann::json& j, const UniformField& f);
void from_json(const nlohmann::json& j, UniformField& f);
void to_json(nlohmann::json& j, const StageReflection& r);
void from_json(const nlohmann::json& j, StageReflection& r);

}  // namespace fx
