// D3D9 assembly without a GL context: what the front end makes of `asm { }` blocks (the
// generated HLSL, where its lines point, the uniforms and samplers it adds) and how malformed
// assembly is reported. What the instructions compute is tests/runtime/asm_test.cpp's job; the
// error messages per construct are tests/fx/errors/asm_*.fx.
#include <gtest/gtest.h>

#include <stdexcept>

#include "fx/effect_compiler.h"
#include "glsl_check.h"

namespace {

std::unique_ptr<fx::CompiledEffect> compile(const std::string& source) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  return fx::compile_effect_source("asm.fx", source, options);
}

TEST(AsmFrontEnd, ShaderVariablesAndPassStatesBecomeCompiledFunctions) {
  auto r = compile(R"(float4x4 M;
VertexShader VS = asm {
  vs_1_1
  dcl_position v0
  m4x4 oPos, v0, c0   ; it's a ';' comment: quotes inside are fine
};
technique T { pass P {
  VertexShaderConstant4[0] = <M>;
  VertexShader = (VS);
  PixelShader = asm { ps.1.4 def c0, 1, 0.5, 0.25, 1 mov r0, c0 };
} })");
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  const fx::PassProgram& p = *r->techniques.at(0).passes.at(0);
  EXPECT_EQ(p.vertex.profile, "vs_1_1");
  EXPECT_EQ(p.pixel.profile, "ps_1_4");
  EXPECT_FALSE(p.generated_vertex);
  EXPECT_FALSE(p.generated_pixel);
  // One HLSL statement per instruction, reading the constant registers from the per-shader
  // array the runtime fills from the device (register(vs, c0)).
  EXPECT_NE(p.vertex.hlsl.find("dot(v0, fx9asm0_c[3])"), std::string::npos) << p.vertex.hlsl;
  EXPECT_NE(p.pixel.hlsl.find("const float4 c0 = float4(1.0, 0.5, 0.25, 1.0);"), std::string::npos)
      << p.pixel.hlsl;
  const fx::Variable* c = r->effect->find_variable("fx9asm0_c");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->register_binding, "vs,c0");
  EXPECT_EQ(c->array_dims, std::vector<uint32_t>{4});
  EXPECT_EQ(fx9_test::check_glsl_program(p.vertex.glsl, p.pixel.glsl), "");
  // translate --hlsl lists it.
  std::string listing = fx::format_listing(*r, true);
  EXPECT_NE(listing.find("void fx9asm1("), std::string::npos);
}

TEST(AsmFrontEnd, GeneratedLinesPointAtTheirInstructions) {
  // A glslang error in generated code would land on the instruction: check the line map through
  // an instruction the emitter keeps on its own line.
  auto r = compile("technique T { pass P { PixelShader = asm {\n  ps_2_0\n  def c0, 1, 2, 3, 4\n"
                   "  mov r0, c0\n  mov oC0, r0.wzyx\n}; } }");
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  const fx::Function* f = nullptr;
  for (const fx::Function& fn : r->effect->functions)
    if (fn.name == "fx9asm0") f = &fn;
  ASSERT_TRUE(f);
  // The tokens of "oC0 = r0.wzyx" carry line 5, column 3 (the instruction's).
  bool found = false;
  for (uint32_t i = f->tokens.begin; i < f->tokens.end; ++i) {
    const fx::Token& t = r->effect->tokens[i];
    if (t.text == "wzyx") {
      found = true;
      EXPECT_EQ(t.loc.line, 5u);
      EXPECT_EQ(t.loc.col, 3u);
    }
  }
  EXPECT_TRUE(found);
}

TEST(AsmFrontEnd, ReusedParsesPointAtTheirOwnInstructions) {
  // The parse of generated code is kept per process: the same block lower down in another
  // effect generates the same text, and its tokens must still point at its own lines.
  const std::string block =
      "technique T { pass P { PixelShader = asm {\n  ps_2_0\n"
      "  def c0, 1, 2, 3, 4\n  mov r0, c0\n  mov oC0, r0.wzyx\n}; } }";
  for (uint32_t shift : {0u, 3u, 0u}) {
    auto r = compile(std::string(shift, '\n') + block);
    ASSERT_TRUE(r->ok()) << r->format_diagnostics();
    const fx::Function* f = nullptr;
    for (const fx::Function& fn : r->effect->functions)
      if (fn.name == "fx9asm0") f = &fn;
    ASSERT_TRUE(f);
    EXPECT_EQ(f->loc.line, 1u + shift);  // the block's own location (the function's name)
    size_t found = 0;
    for (uint32_t i = f->tokens.begin; i < f->tokens.end; ++i) {
      const fx::Token& t = r->effect->tokens[i];
      if (t.text != "wzyx") continue;
      ++found;
      EXPECT_EQ(t.loc.line, 5u + shift);
      EXPECT_EQ(t.loc.col, 3u);
    }
    EXPECT_EQ(found, 1u);
  }
}

TEST(AsmFrontEnd, ErrorsAreLocatedWithFileLineAndColumn) {
  auto r = compile("technique T { pass P { PixelShader = asm {\n  ps_1_1\n  tex t0\n  mul r0, t0, c9\n}; } }");
  ASSERT_FALSE(r->ok());
  std::string text = r->format_diagnostics();
  EXPECT_NE(text.find("asm.fx:4:15: error: register 'c9' is outside ps_1_1's c0..c7"), std::string::npos)
      << text;
}

TEST(AsmFrontEnd, EveryProfileSpellingIsAccepted) {
  for (const char* v : {"vs_1_1", "vs.1.1", "vs_2_0", "vs_2_x", "vs_2_sw", "vs_3_0", "VS_3_0"}) {
    auto r = compile(std::string("technique T { pass P { VertexShader = asm { ") + v +
                     "\n dcl_position v0\n" + (std::string(v).find('3') != std::string::npos ? " dcl_position o0\n mov o0, v0" : " mov oPos, v0") +
                     " }; } }");
    EXPECT_TRUE(r->ok()) << v << "\n" << r->format_diagnostics();
  }
  for (const char* v : {"ps_1_1", "ps_1_2", "ps_1_3", "ps.1.4", "ps_2_0", "ps_2_x", "ps_2_a", "ps_2_b", "ps_3_0"}) {
    bool sm1 = std::string(v).find("1_") != std::string::npos || std::string(v).find("1.") != std::string::npos;
    auto r = compile(std::string("technique T { pass P { PixelShader = asm { ") + v +
                     (sm1 ? "\n mov r0, c0" : "\n mov oC0, c0") + " }; } }");
    EXPECT_TRUE(r->ok()) << v << "\n" << r->format_diagnostics();
  }
}

// ps_3_0 reads its input registers by the loop counter (v[aL + n]); the profiles without
// indexed inputs say so at the operand.
TEST(AsmFrontEnd, InputRegistersIndexedByTheLoopCounter) {
  auto r = compile(R"(technique T { pass P {
  PixelShader = asm {
    ps_3_0
    defi i0, 2, 1, 1, 0
    dcl_texcoord0 v0
    dcl_texcoord1 v1
    dcl_texcoord2 v2
    mov r0, v0
    loop aL, i0
      add r0, r0, v[aL]
      add r0, r0, v0[aL + 1]
    endloop
    mov oC0, r0
  };
} })");
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  const std::string& h = r->techniques.at(0).passes.at(0)->pixel.hlsl;
  EXPECT_NE(h.find("fx9_v[int(aL)]"), std::string::npos) << h;
  EXPECT_NE(h.find("fx9_v[int(aL) + 1]"), std::string::npos) << h;
  EXPECT_NE(h.find("fx9_v[2] = v2;"), std::string::npos) << h;
  EXPECT_NE(h.find("fx9_v[3] = float4(0.0, 0.0, 0.0, 0.0);"), std::string::npos) << h;
  auto old = compile("technique T { pass P { PixelShader = asm { ps_2_0 dcl t0 mov r0, v[aL] mov oC0, r0 }; } }");
  EXPECT_FALSE(old->ok());
  EXPECT_NE(old->format_diagnostics().find("input registers are indexed only in ps_3_0, by aL"), std::string::npos)
      << old->format_diagnostics();
}

TEST(AsmFrontEnd, AnAsmBlockOutsideAShaderStateIsAnError) {
  auto r = compile("technique T { pass P { ZEnable = asm { ps_2_0 }; } }");
  ASSERT_FALSE(r->ok());
  EXPECT_NE(r->format_diagnostics().find("an asm block can only be the value of VertexShader or PixelShader"),
            std::string::npos)
      << r->format_diagnostics();
}

}  // namespace

namespace {

TEST(AsmFrontEnd, StandAloneAssemblyFilesAreOnePass) {
  for (const char* file : {"tests/fx/standalone/asm_transform.vsh", "tests/fx/standalone/asm_modulate.psh"}) {
    fx::CompileOptions options;
    options.translate.use_cache = false;
    auto r = fx::compile_effect_file(std::string(FX9_SOURCE_DIR) + "/" + file, options);
    ASSERT_TRUE(r->ok()) << file << "\n" << r->format_diagnostics();
    const fx::PassProgram& p = *r->techniques.at(0).passes.at(0);
    bool vertex = std::string(file).find(".vsh") != std::string::npos;
    EXPECT_EQ(vertex ? p.vertex.profile : p.pixel.profile, vertex ? "vs_1_1" : "ps_1_4");
    EXPECT_EQ(vertex ? p.generated_pixel : p.generated_vertex, true);
  }
  // An HLSL .vsh is not assembly: it still needs a profile and an entry point.
  EXPECT_EQ(fx::assembly_version("float4x4 M : register(c0);"), "");
  EXPECT_EQ(fx::assembly_version("; comment\n// another\n  ps.1.4\n tex t0"), "ps.1.4");
  EXPECT_EQ(fx::assembly_version("/* x */ vs_2_x"), "vs_2_x");
  EXPECT_EQ(fx::assembly_version("; header\n#define CV_ONE 1\n#define CV_MAT 4\nvs.1.1\n"), "vs.1.1");
}

TEST(AsmFrontEnd, ErrorsInAStandAloneFileNameThatFile) {
  fx::CompileOptions options;
  options.preprocess.read_file = [](const std::string& path) -> std::optional<std::string> {
    if (path.find("bad.psh") == std::string::npos) return std::nullopt;
    return std::string("ps_2_0\n  mov oC0, c40\n");
  };
  auto r = fx::compile_effect_file("bad.psh", options);
  ASSERT_FALSE(r->ok());
  EXPECT_NE(r->format_diagnostics().find("bad.psh:2:12: error: register 'c40' is outside ps_2_0's c0..c31"),
            std::string::npos)
      << r->format_diagnostics();
}

}  // namespace

namespace {

TEST(FixedFunctionFrontEnd, FvfAndStatesChooseTheVertexStage) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  auto r = fx::compile_effect_file(std::string(FX9_SOURCE_DIR) + "/tests/fx/compat/fixed_function.fx", options);
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  auto pass = [&](const std::string& tech, size_t p) -> const fx::PassProgram& {
    for (const fx::TechniqueResult& t : r->techniques)
      if (t.name == tech) return *t.passes.at(p);
    throw std::runtime_error("no technique " + tech);
  };
  EXPECT_TRUE(pass("FixedFunctionLit", 0).fixed_function_transform);
  EXPECT_TRUE(pass("FlexibleVertexFormats", 0).fixed_function_transform);
  EXPECT_FALSE(pass("FlexibleVertexFormats", 1).fixed_function_transform);  // XYZRHW
  EXPECT_TRUE(pass("FlexibleVertexFormats", 1).generated_vertex);
  EXPECT_FALSE(pass("NoShadersAtAll", 0).fixed_function_transform);
  EXPECT_FALSE(pass("VertexShaderOnly", 0).generated_vertex);
  EXPECT_TRUE(pass("VertexShaderOnly", 0).generated_pixel);
  // A post-processing pass that switches lighting off defensively keeps its screen-space quad.
  auto post = fx::compile_effect_source("post.fx", R"(texture t; sampler s = sampler_state { Texture = <t>; };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T { pass P { Lighting = FALSE; FogEnable = FALSE; ZEnable = FALSE; PixelShader = compile ps_2_0 PS(); } })",
                                        options);
  ASSERT_TRUE(post->ok()) << post->format_diagnostics();
  EXPECT_TRUE(post->techniques.at(0).passes.at(0)->generated_vertex);
  EXPECT_FALSE(post->techniques.at(0).passes.at(0)->fixed_function_transform);
  // TextureFactor = -1 is the D3DCOLOR 0xFFFFFFFF; the lit pass reads two textures and fogs.
  EXPECT_NE(pass("FlexibleVertexFormats", 1).pixel.hlsl.find("fx9_tfactor = float4(1.0, 1.0, 1.0, 1.0)"), std::string::npos);
  const std::string& lit = pass("FixedFunctionLit", 0).pixel.hlsl;
  EXPECT_NE(lit.find("tex2D(fx9stage1"), std::string::npos);
  EXPECT_NE(lit.find("fx9_fog"), std::string::npos);
}

}  // namespace
