// The HLSL writer: an instruction model (model.h) as an HLSL function over float4 register
// variables, one statement line per instruction, each pointing at the instruction it came from.
// What each register becomes (uniform arrays, stage samplers, the entry point's inputs and
// outputs by D3D9's semantics) is described in asm_shader.h; the semantics of each instruction
// follow the D3D9 reference rasterizer's documentation.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fx/ast.h"
#include "fx/diagnostics.h"
#include "model.h"

namespace fx {

// One texture-stage value an assembly shader reads from the pass (BumpEnvMat00[n], ...): an
// HLSL expression, or empty for D3D9's default.
struct AsmStageStates {
  std::string bump_env_mat[8][4];  // 00, 01, 10, 11
  std::string bump_env_lscale[8], bump_env_loffset[8];
  TextureDim texture_dim[16] = {};  // the texture bound to each stage, when the pass says
  bool projected[8] = {};           // TextureTransformFlags[n] has D3DTTFF_PROJECTED
  uint32_t count[8] = {};           // TextureTransformFlags[n] & 0xff: D3DTTFF_COUNTn (0 disabled)
};

struct AsmShader {
  std::string profile;        // the profile compile expressions name: vs_1_1, ps_1_4, ps_2_a, ...
  std::string function;       // name of the generated function
  // The HLSL function, a line per statement, each with the assembly line it came from.
  std::vector<std::pair<std::string, SourceLoc>> lines;
  // Uniforms and samplers the function reads, for the effect to declare.
  struct Uniform {
    std::string type, name, register_binding;
    uint32_t count = 1;
  };
  std::vector<Uniform> uniforms;
  struct Sampler {
    std::string name;
    TextureDim dim = TextureDim::Tex2D;
    uint32_t reg = 0;
  };
  std::vector<Sampler> samplers;
};

namespace shader_asm {

// The program as the HLSL function `name`; `stages` may be null (D3D9 defaults). Errors (what
// the model can say but fx9 cannot write, unbalanced flow control, slot counts) are located at
// the instruction; nullopt when there was one.
std::optional<AsmShader> write_hlsl(const Program& program, const std::string& name,
                                    const AsmStageStates* stages, SourceLoc block_loc,
                                    Diagnostics& diags);

}  // namespace shader_asm

// The HLSL helper functions generated assembly calls (fx9asm_select, ...), once per effect.
const std::string& asm_helper_source();

}  // namespace fx
