// D3D9's fixed-function pipeline as generated HLSL, from a pass's states: the vertex stage
// (World/View/Projection transforms, lights and material, vertex fog, texture-coordinate
// generation and transforms) for passes without a vertex shader that ask for transformed
// vertices, and the pixel stage (the texture-stage cascade ColorOp/AlphaOp with their
// arguments, ResultArg, TextureFactor, bump mapping, specular add, fog) for passes without a
// pixel shader. Formulas follow the D3D9 documentation ("Mathematics of Lighting", "Texture
// Blending", "Fog Formulas"); each distinct state combination is its own program.
//
// State values that select code (ops, arguments, light types, enables) are evaluated when the
// pass is translated (parameters through TranslateOptions::parameter_value, else their
// initializers); colours, vectors and matrices stay expressions of the effect's parameters,
// so setting a parameter needs no new program.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "fx/ast.h"
#include "fx/diagnostics.h"
#include "fx/validate.h"

namespace fx {

// Texture stages read stage n's texture through this sampler (declared by lower_asm_shaders
// for every Texture[n] / Sampler[n] pass state, register(s<n>)).
std::string stage_sampler_name(uint32_t stage, TextureDim dim);

// A pass without a vertex shader gets D3D9's transform and lighting when its FVF has an
// untransformed position, or (without an FVF) it sets a transform, a light, a material,
// Lighting = TRUE, vertex fog, NormalizeNormals or texture-coordinate generation; otherwise its
// vertices are pre-transformed (XYZRHW), as post-processing quads send them.
bool uses_fixed_function_transform(const Effect& fx, const Pass& pass, const ValueLookup* values);
// Whether the pass sets a table (pixel) fog mode with fog on: pre-transformed vertices are then
// fogged by their z, else by their specular alpha (D3D9's rule for XYZRHW vertices).
bool uses_table_fog(const Effect& fx, const Pass& pass, const ValueLookup* values);

// D3D9's fog blend after the pixel stage: the fixed-function texture stages, and vs/ps 1.x-2.x
// shaders (D3D9 fogs their output the same way; 3.0 shaders fog themselves). What the FOG
// varying holds depends on the vertex stage that wrote it:
struct FogInput {
  std::string varying;  // the FOG0 input's expression; empty when the vertex stage writes none
  // fx9's generated vertex stage wrote it: the fog factor, or under table fog the depth to fog
  // by (see fixed_function_vertex_stage). A vertex shader's oFog is always the factor, and
  // table fog then fogs by the pixel's z.
  bool from_generated_vertex_stage = false;
  std::string pixel_depth;  // the pixel's z in 0..1 (D3D9's depth), for table fog
};
// Whether the pass sets ShadeMode = FLAT: colour inputs of every pixel stage, shaders' too, then
// take the triangle's first vertex's values.
bool flat_shading(const Effect& fx, const Pass& pass, const ValueLookup* values);
// Whether the pass turns fog on (FogEnable).
bool fog_enabled(const Effect& fx, const Pass& pass, const ValueLookup* values);
// Whether table fog (by the pixel's depth) rather than the FOG varying decides the fog.
bool fogs_by_pixel_depth(const Effect& fx, const Pass& pass, const ValueLookup* values, const FogInput& in);
// The statement that fogs `color` (a float4 lvalue) as the drivers do: lerp towards FogColor
// by the saturated fog factor, alpha untouched. A vertex shader that writes no fog with vertex
// fog on leaves the register 0, which fogs the pixel fully (Wine's fog_with_shader_test,
// recorded on Windows).
std::string fog_blend(const Effect& fx, const Pass& pass, const ValueLookup* values, const FogInput& in,
                      const std::string& color);

struct FixedFunctionRequest {
  const Effect* effect = nullptr;
  const Pass* pass = nullptr;
  const ValueLookup* values = nullptr;
  bool pixel_offset = true;  // TranslateOptions::d3d9_pixel_offset
  bool alpha_test = true;
  // Pixel stage: whether fx9's fixed-function vertex stage feeds it (texture stage n then reads
  // TEXCOORDn, else TEXCOORD<TexCoordIndex[n]>), and what the vertex stage writes.
  bool transformed_by_fixed_function = false;
  bool after_vertex_shader = false;  // a compiled vertex shader feeds it (its oFog is the factor)
  std::set<std::string> varyings;
  // Vertex stage: the semantics the pixel stage reads (TEXCOORDn, COLOR0, COLOR1, FOG0).
  std::vector<std::string> outputs;
};

// The semantics the fixed-function pixel stage of `pass` reads.
std::vector<std::string> fixed_function_pixel_inputs(const Effect& fx, const Pass& pass,
                                                     const ValueLookup* values, bool after_ff_vertex);

// `void fx9_entry(...) { ... }`, one line per element.
std::vector<std::string> fixed_function_vertex_stage(const FixedFunctionRequest& request,
                                                     Diagnostics& diags);
std::vector<std::string> fixed_function_pixel_stage(const FixedFunctionRequest& request,
                                                    Diagnostics& diags);

}  // namespace fx
