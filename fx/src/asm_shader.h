// D3D9 shader assembly (vs_1_1..vs_3_0, ps_1_1..ps_3_0), as fxc accepts it in `asm { ... }`
// blocks and .vsh/.psh files, parsed and rewritten as an HLSL function over float4 register
// variables. The function joins the effect like a user function, so the rest of fx9 (the
// wrapper entry point, glslang, SPIRV-Cross, reflection, the line map, the runtime) treats an
// assembly shader exactly like `compile vs_3_0 fn()`.
//
// Where each register comes from:
//   c#, i#, b#     a uniform array per shader, `fx9asm<N>_c : register(vs, c0)` (and _i, _b),
//                  which the runtime fills from the device's constant registers
//                  (VertexShaderConstant[n] = ... pass states, SetVertexShaderConstantF);
//                  `def`/`defi`/`defb` values are constants of the function and win over both
//   s#, stage n    a sampler `fx9asm_s<n> : register(s<n>)`, which reads the device's texture
//                  stage n (the pass's Texture[n] / Sampler[n] states, SetTexture)
//   v#, t#, o...   the entry point's inputs and outputs, by D3D9's semantics
// Semantics follow the D3D9 reference rasterizer's documentation of each instruction.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "asm/hlsl_writer.h"
#include "asm/model.h"
#include "fx/ast.h"
#include "fx/diagnostics.h"

namespace fx {

// Parses and translates the assembly in `range` of `tokens` (the text between `asm {` and `}`).
// `name` is the function to generate; `stages` may be null (D3D9 defaults). Errors are located
// at the offending instruction or operand; nullopt when there was one.
std::optional<AsmShader> translate_asm(const std::vector<Token>& tokens, TokenRange range,
                                       const std::string& name, const AsmStageStates* stages,
                                       SourceLoc block_loc, Diagnostics& diags);

// The same from an instruction model another reader made (D3D9 bytecode: see
// bytecode/shader_bytecode.h): the profile checks, then the HLSL writer.
std::optional<AsmShader> translate_asm_program(const shader_asm::Program& program,
                                               const std::string& name,
                                               const AsmStageStates* stages, SourceLoc block_loc,
                                               Diagnostics& diags);

// The HLSL helper functions generated assembly calls (fx9asm_select, ...), once per effect
// (asm/hlsl_writer.cpp).
const std::string& asm_helper_source();

// Replaces every `asm { ... }` shader of the effect (pass states and shader variables) by
// `compile <profile> fx9asm<N>()` of a generated function added to the effect, with the
// uniforms and samplers it reads. Runs after parsing.
void lower_asm_shaders(Effect& effect, Diagnostics& diags);

}  // namespace fx
