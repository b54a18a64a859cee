// A vertex and a pixel shader without an effect, as a D3D9 program sets them with
// SetVertexShader / SetPixelShader: each file is compiled in fxc's stand-alone form
// (/T profile /E entry), each stage has its own constant table (as ID3DXConstantTable), and
// what a shader binds by register comes from the device: SetShaderConstantF/I/B on the
// renderer for register(cN)/(iN)/(bN) constants, Renderer::set_texture(stage) for
// `sampler s : register(sN)`. Render states are the renderer's.
//
//   auto sh = rt::Shader::create(renderer, {"blur.vsh", "vs_2_0"}, {"blur.psh", "ps_2_0"}, {},
//   errors); rt::Parameters& ps = sh->constants(rt::ShaderStage::Pixel);
//   ps.set_float(ps.parameter_by_name(rt::kNoHandle, "radius"), 2.0f);
//   renderer.set_texture(0, &image);
//   sh->draw_quad();
//
// Either file may be left empty: a pixel shader alone gets fx9's pre-transformed vertex stage
// (the quad D3D9 post-processing draws), a vertex shader alone the fixed-function pixel stage
// (its COLOR0).
#pragma once

#include <memory>
#include <string>

#include "fx/effect_compiler.h"
#include "runtime/parameters.h"
#include "runtime/renderer.h"

namespace rt {

class Shader {
 public:
  struct Source {
    std::string path;  // "" for none
    std::string profile;
    std::string entry = "main";
  };
  // The options' preprocessor settings (defines, include folders) apply to both files.
  static std::unique_ptr<Shader> create(Renderer& renderer, const Source& vertex,
                                        const Source& pixel, const fx::CompileOptions& options,
                                        std::string& errors);
  ~Shader();
  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;

  // The stage's constant table: its uniforms and samplers by name, with the Parameters calls.
  Parameters& constants(ShaderStage stage);

  // As rt::Effect draws: a quad with D3D9's texel mapping, a clip-space quad, or user vertices.
  Status draw_quad();
  Status draw_clip_quad();
  Status draw_vertices(const QuadVertex* vertices, size_t count, bool strip);

  // The stand-alone compile of a stage's file (the generated stage's, when it has none).
  const fx::CompiledEffect& compiled(ShaderStage stage) const;

  struct Impl;

 private:
  explicit Shader(Renderer& renderer);
  Status draw(bool clip_space);
  Renderer& renderer_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rt
