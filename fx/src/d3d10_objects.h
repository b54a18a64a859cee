// D3D10-style texture objects inside D3D9 effects (MonoGame's "HiDef" style): `Texture2D t;
// SamplerState s { ... };` sampled as `t.Sample(s, uv)`. fx9 lowers each (texture, sampler) pair
// to a D3D9 combined sampler, so the rest of the pipeline (the emitter, glslang's DX9 mode,
// reflection and the runtime's sampler binding) sees only `sampler2D` and `tex2D`.
//
//   t.Sample(s, uv)            -> tex2D(fx9_t_s, uv)
//   t.SampleLevel(s, uv, lod)  -> tex2Dlod(fx9_t_s, fx9_lod(uv, lod))
//   t.SampleBias(s, uv, b)     -> tex2Dbias(fx9_t_s, fx9_lod(uv, b))
//   t.SampleGrad(s, uv, x, y)  -> tex2Dgrad(fx9_t_s, uv, x, y)
//   t.SampleCmp(s, uv, ref)    -> fx9_sample_cmp(fx9_t_s, uv, ref, ComparisonFunc)
//   t.Load(p)                  -> fx9_load(fx9_t_load, p, fx9_size_t)
//   t.GetDimensions(w, h)      -> fx9_dims(fx9_size_t, w, h)
// fx9_size_t is a uniform the runtime fills with (width, height, depth, mip levels) of the
// texture bound to t; fx9_t_load is a point sampler with a black border, as Load reads.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fx/ast.h"
#include "fx/reflection.h"

namespace fx {

struct ObjectCall {
  std::string texture, method, sampler;  // sampler empty for Load and GetDimensions
  TextureDim dim = TextureDim::Tex2D;
  uint32_t first_kept = 0;  // first token the rewrite keeps (the arguments after the sampler)
  uint32_t close = 0;       // the call's ')'
};

// A texture-object method call starting at token i (the texture's name), within [i, end).
std::optional<ObjectCall> match_object_call(const Effect& effect, uint32_t i, uint32_t end);

// The replacement text for the tokens [i, first_kept) and for the closing ')'.
struct ObjectCallRewrite {
  std::string prefix, close;
};
ObjectCallRewrite rewrite_object_call(const Effect& effect, const ObjectCall& call);

// Adds the combined samplers the effect's object calls need (call after parsing).
void lower_d3d10_objects(Effect& effect);

// HLSL helpers the rewrites call (emitted once per stage that uses them).
const char* object_call_helpers();

std::string combined_sampler_name(const std::string& texture, const std::string& sampler);
// The uniform that carries a texture's size, "fx9_size_<texture>".
std::string texture_size_uniform(const std::string& texture);

}  // namespace fx
