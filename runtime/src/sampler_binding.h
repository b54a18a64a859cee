// GL sampler objects for an effect's samplers, and binding them for a draw: each sampler's
// texture (its sampler_state's, else the device's SetTexture stage, as D3D9 binds
// `sampler s : register(s0)`) and its D3D9 sampler states (the sampler_state block, then the
// pass's MinFilter[i] = ... overrides), decoded to GL once per change.
// Shared by rt::Effect and rt::Shader.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>

#include "fx/ast.h"
#include "fx/reflection.h"
#include "fx/states.h"
#include "runtime/gl.h"
#include "runtime/renderer.h"

namespace rt {

class ParameterStore;

// D3DSAMPLERSTATETYPE ids.
enum : uint32_t {
  SAMP_ADDRESSU = 1,
  SAMP_ADDRESSV,
  SAMP_ADDRESSW,
  SAMP_BORDERCOLOR,
  SAMP_MAGFILTER,
  SAMP_MINFILTER,
  SAMP_MIPFILTER,
  SAMP_MIPMAPLODBIAS,
  SAMP_MAXMIPLEVEL,
  SAMP_MAXANISOTROPY,
  SAMP_SRGBTEXTURE,
  SAMP_COUNT = 14
};
// A sampler's D3D9 state, as last decoded to its GL sampler object.
struct SamplerValues {
  std::array<uint32_t, SAMP_COUNT> v{};
  std::array<float, 4> border{0, 0, 0, 0};
  SamplerValues() {
    for (const fx::StateInfo& s : fx::sampler_states()) v[s.d3d_id] = s.default_value;
  }
  bool operator==(const SamplerValues&) const = default;
};

// Per sampler unit, D3DSAMPLERSTATETYPE id -> value set by the pass.
using SamplerOverrides = std::array<std::map<uint32_t, uint32_t>, 16>;

class SamplerBinder {
 public:
  explicit SamplerBinder(const Gl& gl) : g_(gl) {}
  ~SamplerBinder();
  SamplerBinder(const SamplerBinder&) = delete;
  SamplerBinder& operator=(const SamplerBinder&) = delete;

  // One GL sampler object per non-static sampler of `fx`.
  void create(const fx::Effect& fx);
  // Binds the samplers `stages` read; `overrides` may be null.
  void bind(const fx::Effect& fx, const ParameterStore& params, Renderer& renderer,
            std::initializer_list<const fx::StageReflection*> stages,
            const SamplerOverrides* overrides);

 private:
  const Gl& g_;
  std::map<std::string, GLuint> samplers_;
  std::map<GLuint, SamplerValues> applied_;
};

}  // namespace rt
