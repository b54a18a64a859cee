// Real-world effect syntax: tests/fx/compat/*.fx are fx9's own fixtures written from the
// patterns public D3D9 effects use (MonoGame and XNA templates, SpriteBatch shaders, DirectX SDK
// post-processing, FX Composer and RenderMonkey exports, Wine's d3dx9 test effects). Each must
// compile without errors, every technique must be valid, and every pass's GLSL must link.
// The tests below the sweep check what each construct was translated into.
#include <gtest/gtest.h>

#include <algorithm>

#include "fixtures.h"
#include "fx/effect_compiler.h"
#include "fx/states.h"
#include "fx/validate.h"
#include "glsl_check.h"

namespace {

std::string compat(const std::string& name) {
  return fx9_test::source_path("tests/fx/compat/" + name);
}

std::unique_ptr<fx::CompiledEffect> compile(const std::string& path) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  return fx::compile_effect_file(path, options);
}

class CompatEffect : public ::testing::TestWithParam<std::string> {};

TEST_P(CompatEffect, CompilesEveryTechniqueAndTheGlslLinks) {
  auto r = compile(GetParam());
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  ASSERT_FALSE(r->techniques.empty());
  for (const fx::TechniqueResult& t : r->techniques) {
    EXPECT_TRUE(t.valid) << t.name;
    for (const auto& pass : t.passes) {
      ASSERT_TRUE(pass) << t.name;
      EXPECT_EQ(fx9_test::check_glsl_program(pass->vertex.glsl, pass->pixel.glsl), "")
          << t.name << " / " << pass->pass << "\n"
          << pass->pixel.hlsl;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, CompatEffect,
                         ::testing::ValuesIn(fx9_test::list_files(
                             fx9_test::source_path("tests/fx/compat"), ".fx")),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return fx9_test::file_test_name(param_info.param);
                         });

TEST(Compat, ThereAreAtLeastTwentyFixtures) {
  EXPECT_GE(fx9_test::list_files(fx9_test::source_path("tests/fx/compat"), ".fx").size(), 20u);
}

const fx::Variable& variable(const fx::CompiledEffect& r, const std::string& name) {
  const fx::Variable* v = r.effect->find_variable(name);
  EXPECT_TRUE(v) << name;
  static const fx::Variable none;
  return v ? *v : none;
}

const fx::PassProgram& pass(const fx::CompiledEffect& r, size_t technique, size_t p = 0) {
  return *r.techniques.at(technique).passes.at(p);
}

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(Compat, EncodingsReadAsTheSameEffect) {
  auto utf8 = compile(compat("bom.fx"));
  for (const char* other : {"utf16le.fx", "utf16be.fx"}) {
    auto r = compile(compat(other));
    ASSERT_TRUE(r->ok()) << r->format_diagnostics();
    EXPECT_EQ(fx::dump_ast(*r->effect), fx::dump_ast(*utf8->effect)) << other;
    // Lines and columns are the decoded text's: the technique is on line 18, as in bom.fx.
    EXPECT_EQ(r->effect->techniques[0].loc.line, 18u) << other;
  }
  EXPECT_EQ(utf8->effect->variables[0].loc.col, 10u);  // float4x4 WorldViewProjection after a BOM
  auto crlf = compile(compat("crlf_noeol.fx"));
  ASSERT_TRUE(crlf->ok());
  EXPECT_EQ(crlf->effect->techniques[0].loc.line, 7u);
}

TEST(Compat, HlslTypeNames) {
  auto r = compile(compat("types_matrix_vector.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  const fx::Type& world = variable(*r, "World").type;
  EXPECT_TRUE(world.is_matrix);
  EXPECT_EQ(world.rows * world.cols, 16u);
  const fx::Variable& bones = variable(*r, "Bones");
  EXPECT_EQ(bones.type.rows, 4u);
  EXPECT_EQ(bones.type.cols, 3u);
  EXPECT_EQ(bones.array_dims, std::vector<uint32_t>{4});
  EXPECT_EQ(variable(*r, "LightDir").type.cols, 4u);
  EXPECT_EQ(variable(*r, "Tint").type.cols, 3u);
  EXPECT_EQ(variable(*r, "Flags").type.base, fx::BaseType::Uint);
  EXPECT_EQ(variable(*r, "Ambient").type.cols, 4u);  // typedef float4 color4
  EXPECT_EQ(variable(*r, "Vol").type.dim, fx::TextureDim::Tex3D);
  EXPECT_EQ(variable(*r, "Cube").type.dim, fx::TextureDim::Cube);
}

TEST(Compat, EffectKeywordsInAnyCase) {
  auto r = compile(compat("case_keywords.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  ASSERT_EQ(r->techniques.size(), 3u);
  EXPECT_EQ(variable(*r, "Rotation").type.name, "matrix");  // written Matrix
  EXPECT_EQ(variable(*r, "DiffuseMap").type.base, fx::BaseType::Texture);
  EXPECT_EQ(variable(*r, "DiffuseSampler").type.base, fx::BaseType::Sampler);
  EXPECT_TRUE(pass(*r, 1, 0).generated_vertex);  // VertexShader = null
  EXPECT_TRUE(pass(*r, 1, 1).generated_pixel);   // PixelShader = 0
  auto xna = compile(compat("xna_texture_named_texture.fx"));
  ASSERT_TRUE(xna->ok()) << xna->format_diagnostics();
  EXPECT_EQ(variable(*xna, "Texture").type.base, fx::BaseType::Texture);
}

TEST(Compat, ConstantArraySizes) {
  auto r = compile(compat("array_constants.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  EXPECT_EQ(variable(*r, "taps").array_dims, std::vector<uint32_t>{13});
  EXPECT_EQ(variable(*r, "weights").array_dims, std::vector<uint32_t>{8});
  EXPECT_EQ(variable(*r, "more").array_dims, std::vector<uint32_t>{9});
  EXPECT_EQ(variable(*r, "w2").array_dims, std::vector<uint32_t>{3});
  EXPECT_EQ(variable(*r, "colors").array_dims, std::vector<uint32_t>{2});
  EXPECT_EQ(variable(*r, "extra").array_dims, std::vector<uint32_t>{10});
}

TEST(Compat, IncludesResolveAsWindowsDoes) {
  auto r = compile(compat("include_case.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  std::string d = r->format_diagnostics(false);
  EXPECT_TRUE(has(d, "warning: 'inc/common.fxh' is 'inc/Common.fxh' on disk")) << d;
}

TEST(Compat, D3D10ObjectsBecomeCombinedSamplers) {
  auto r = compile(compat("hidef_d3d10.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  const fx::Variable& combined = variable(*r, "fx9_DiffuseTexture_DiffuseSampler");
  EXPECT_EQ(combined.type.base, fx::BaseType::Sampler);
  const std::string& hlsl = pass(*r, 0).pixel.hlsl;
  EXPECT_TRUE(has(hlsl, "tex2D(fx9_DiffuseTexture_DiffuseSampler, input.UV)")) << hlsl;
  EXPECT_TRUE(has(hlsl, "texCUBElod(fx9_EnvMap_EnvSampler, fx9_lod(")) << hlsl;
  EXPECT_TRUE(has(hlsl, "fx9_dims(fx9_size_DiffuseTexture,")) << hlsl;
  bool reflected = false;
  for (const auto& s : pass(*r, 0).pixel.reflection.samplers)
    reflected = reflected || s.name == "fx9_DiffuseTexture_DiffuseSampler";
  EXPECT_TRUE(reflected);
  // The D3D10 filter spelling maps to the D3D9 filters.
  const fx::StateInfo* filter = fx::find_sampler_state("Filter");
  ASSERT_TRUE(filter);
  EXPECT_EQ(fx::find_state_value(*filter, "MIN_MAG_MIP_LINEAR"), 0x15u);
}

TEST(Compat, MatrixAndArrayInterfacesSpanRegisters) {
  auto r = compile(compat("instancing.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  const fx::PassProgram& p = pass(*r, 0);
  std::vector<std::string> inputs, varyings;
  for (const auto& in : p.vertex.reflection.inputs) inputs.push_back(in.semantic);
  for (const auto& v : p.pixel.reflection.varyings_in) varyings.push_back(v.semantic);
  for (const char* s : {"TEXCOORD1", "TEXCOORD2", "TEXCOORD3", "TEXCOORD4", "COLOR1"})
    EXPECT_NE(std::find(inputs.begin(), inputs.end(), s), inputs.end()) << s;
  for (const char* s : {"TEXCOORD0", "TEXCOORD3", "TEXCOORD5", "COLOR0"})
    EXPECT_NE(std::find(varyings.begin(), varyings.end(), s), varyings.end()) << s;
}

TEST(Compat, EntryPointNamedMainAndRegisterSamplers) {
  auto r = compile(compat("spritebatch_register.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  EXPECT_EQ(variable(*r, "TextureSampler").register_binding, "s0");
  EXPECT_TRUE(has(pass(*r, 0).pixel.hlsl, "fx9_main(")) << pass(*r, 0).pixel.hlsl;
}

TEST(Compat, CompileArgumentsAndDefaultsTakeTheParameterType) {
  auto r = compile(compat("uniform_defaults.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  EXPECT_TRUE(has(pass(*r, 0).pixel.hlsl, "float4(1, 2, 3, 4)")) << pass(*r, 0).pixel.hlsl;
  EXPECT_TRUE(has(pass(*r, 1).pixel.hlsl, "float4(float4(0, 0, 0, 0))") ||
              has(pass(*r, 1).pixel.hlsl, "(float4)(float4(0, 0, 0, 0))"))
      << pass(*r, 1).pixel.hlsl;
  EXPECT_TRUE(has(pass(*r, 2).pixel.hlsl, "(float)(2.0)")) << pass(*r, 2).pixel.hlsl;
}

TEST(Compat, PortabilityMacrosCompileForBothShaderModels) {
  for (bool sm4 : {false, true}) {
    fx::CompileOptions options;
    options.translate.use_cache = false;
    if (sm4) options.preprocess.defines.push_back({"SM4", "1"});
    auto r = fx::compile_effect_file(compat("stock_style.fx"), options);
    ASSERT_TRUE(r->ok()) << r->format_diagnostics();
    EXPECT_EQ(r->techniques.at(0).name, "BasicEffect_Texture");
    EXPECT_EQ(variable(*r, "DiffuseColor").register_binding, sm4 ? "" : "vs,c0");
    EXPECT_EQ(variable(*r, "TextureSampler").register_binding, "s0");
    EXPECT_EQ(pass(*r, 0).pixel.profile, sm4 ? "ps_4_0_level_9_1" : "ps_2_0");
  }
}

TEST(Compat, AnnotationsWithSeveralDeclaratorsAndModifiers) {
  auto r = compile(compat("annotations.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  const fx::Variable& color = variable(*r, "Color");
  ASSERT_EQ(color.annotations.size(), 3u);
  EXPECT_EQ(color.annotations[1].name, "b");
  EXPECT_EQ(variable(*r, "Amount").annotations.size(), 3u);
}

}  // namespace

namespace {

// The value a pass state was given, as text ("" when the pass does not set it).
std::string pass_state(const fx::CompiledEffect& r, size_t technique, size_t p,
                       const std::string& name) {
  std::string value;
  for (const fx::StateAssignment& s : r.effect->techniques.at(technique).passes.at(p).states)
    if (s.name == name) value = fx::expr_to_hlsl(*s.value);
  return value;
}

TEST(Compat, D3D10StateObjectsBecomeD3D9States) {
  auto r = compile(compat("d3d10_state_objects.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  EXPECT_EQ(pass_state(*r, 0, 0, "CullMode"), "1");                   // none
  EXPECT_EQ(pass_state(*r, 0, 0, "DepthBias"), "9.53674316e-07");     // 16 / 2^24
  EXPECT_EQ(pass_state(*r, 0, 0, "SlopeScaleDepthBias"), "1.5");
  EXPECT_EQ(pass_state(*r, 0, 0, "ZWriteEnable"), "0");
  EXPECT_EQ(pass_state(*r, 0, 0, "ZFunc"), "4");                      // LESSEQUAL
  EXPECT_EQ(pass_state(*r, 0, 0, "StencilMask"), "15");
  EXPECT_EQ(pass_state(*r, 0, 0, "AlphaBlendEnable"), "1");
  EXPECT_EQ(pass_state(*r, 0, 0, "SrcBlend"), "5");                   // SRCALPHA
  EXPECT_EQ(pass_state(*r, 0, 0, "DestBlend"), "6");                  // INVSRCALPHA
  EXPECT_EQ(pass_state(*r, 0, 0, "SeparateAlphaBlendEnable"), "1");
  EXPECT_EQ(pass_state(*r, 0, 0, "SrcBlendAlpha"), "1");              // ZERO
  EXPECT_EQ(pass_state(*r, 0, 0, "StencilRef"), "0");
  // NULL objects are D3D10's defaults: back faces culled, no blending, depth test LESS.
  EXPECT_EQ(pass_state(*r, 0, 1, "CullMode"), "3");
  EXPECT_EQ(pass_state(*r, 0, 1, "AlphaBlendEnable"), "0");
  EXPECT_EQ(pass_state(*r, 0, 1, "ZFunc"), "2");
  EXPECT_EQ(pass_state(*r, 0, 1, "BlendFactor"), "4294967295");
  EXPECT_TRUE(r->effect->find_variable("gBlendState") == nullptr);  // not a uniform
}

TEST(Compat, FunctionsTakingD3D10ObjectsAreSpecialisedPerObject) {
  auto r = compile(compat("d3d10_object_parameters.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  const fx::PassProgram& p = pass(*r, 0);
  EXPECT_EQ(p.pixel.function, "PS_fx9_DiffuseMap_LinearWrap");
  const std::string& hlsl = p.pixel.hlsl;
  // One clone per (texture, sampler) pair a call passes, nested calls included.
  EXPECT_TRUE(has(hlsl, "SampleTinted_fx9_DetailMap_LinearWrap( float2 uv, float4 tint)")) << hlsl;
  EXPECT_TRUE(has(hlsl, "tex2D(fx9_DiffuseMap_PointClamp, uv)")) << hlsl;
  // The originals, with their object parameters, are no longer reached.
  EXPECT_FALSE(has(hlsl, "Texture2D")) << hlsl;
}

TEST(Compat, ShaderArgumentsFromGlobalsAndRegisterStates) {
  auto r = compile(compat("fxcomposer1_shader_args.fx"));
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  for (const fx::Diagnostic& d : r->diagnostics.list())
    EXPECT_EQ(d.message.find("not emulated"), std::string::npos) << d.message;
  const fx::Pass& p0 = r->effect->techniques[0].passes[0];
  for (const fx::StateAssignment& s : p0.states) {
    if (s.name == "ZFunc") {
      EXPECT_EQ(fx::eval_number(*r->effect, *s.value, fx::find_pass_state("ZFunc")), 4.0);
    }
  }
  const fx::StateInfo* c4 = fx::find_pass_state("VertexShaderConstant4");
  ASSERT_TRUE(c4);
  EXPECT_EQ(c4->support, fx::Support::Implemented);
  EXPECT_EQ(c4->d3d_id & fx::kShaderConstantCountMask, 4u);
  EXPECT_TRUE(fx::find_pass_state("PixelShaderConstantF")->d3d_id & fx::kShaderConstantPixel);
  // Global parameters passed as compile arguments stay parameters of the shader.
  const std::string& vs = pass(*r, 0).vertex.hlsl;
  EXPECT_TRUE(has(vs, "wvp")) << vs;
}

TEST(StandAlone, UniformEntryParametersBecomeRegisterBoundConstants) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  options.standalone = fx::CompileOptions::StandAlone{"ps_2_0", "main"};
  auto ps = fx::compile_effect_file(
      fx9_test::source_path("tests/fx/standalone/torque_lighting.hlsl"), options);
  ASSERT_TRUE(ps->ok()) << ps->format_diagnostics();
  EXPECT_EQ(variable(*ps, "diffuseMap").register_binding, "S0");
  EXPECT_EQ(variable(*ps, "fogMap").register_binding, "S1");
  EXPECT_EQ(variable(*ps, "ambient").register_binding, "C1");
  EXPECT_EQ(fx::eval_number(*ps->effect, *variable(*ps, "fogDensity").initializer, nullptr), 0.5);
  const fx::PassProgram& p = *ps->techniques[0].passes[0];
  ASSERT_EQ(p.pixel.reflection.samplers.size(), 2u);
  EXPECT_EQ(fx9_test::check_glsl_program(p.vertex.glsl, p.pixel.glsl), "");
}

TEST(StandAlone, ShaderFilesCompileAsFxcTakesThem) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  options.standalone = fx::CompileOptions::StandAlone{"ps_2_0", "main"};
  auto ps = fx::compile_effect_file(fx9_test::source_path("tests/fx/standalone/blur.hlsl"), options);
  ASSERT_TRUE(ps->ok()) << ps->format_diagnostics();
  ASSERT_EQ(ps->techniques.size(), 1u);
  const fx::PassProgram& p = *ps->techniques[0].passes[0];
  EXPECT_TRUE(p.generated_vertex);
  EXPECT_EQ(p.pixel.profile, "ps_2_0");
  ASSERT_EQ(p.pixel.reflection.samplers.size(), 1u);
  EXPECT_EQ(p.pixel.reflection.samplers[0].name, "input");
  bool offsets = false;
  for (const auto& f : p.pixel.reflection.globals.fields) offsets = offsets || f.name == "offsets";
  EXPECT_TRUE(offsets);
  EXPECT_EQ(ps->effect->find_variable("offsets")->register_binding, "c0");

  options.standalone = fx::CompileOptions::StandAlone{"vs_2_0", "VSMain"};
  auto vs = fx::compile_effect_file(fx9_test::source_path("tests/fx/standalone/transform.vsh"), options);
  ASSERT_TRUE(vs->ok()) << vs->format_diagnostics();
  EXPECT_TRUE(vs->techniques[0].passes[0]->generated_pixel);
  EXPECT_EQ(fx9_test::check_glsl_program(vs->techniques[0].passes[0]->vertex.glsl,
                                         vs->techniques[0].passes[0]->pixel.glsl),
            "");
}

// fxc outside the effect profiles parses effect syntax and ignores it, and the effect keywords
// are names there; the same text compiled as an effect is an error at the name.
TEST(StandAlone, EffectSyntaxIsIgnoredAndEffectKeywordsAreNames) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  options.standalone = fx::CompileOptions::StandAlone{"ps_3_0", "main"};
  std::string path = fx9_test::source_path("tests/fx/standalone/effect_syntax_ignored.hlsl");
  auto r = fx::compile_effect_file(path, options);
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  ASSERT_EQ(r->techniques.size(), 1u);  // fx9's own; the file's technique11/10/9 and fxgroup ignored
  EXPECT_EQ(r->techniques[0].name, "standalone");
  EXPECT_TRUE(r->techniques[0].valid);
  EXPECT_TRUE(r->effect->find_variable("pass"));
  const fx::Variable* diffuse = r->effect->find_variable("diffuse");
  ASSERT_TRUE(diffuse);
  EXPECT_FALSE(diffuse->initializer);  // its state block is ignored
  fx::CompileOptions as_effect;
  as_effect.translate.use_cache = false;
  auto e = fx::compile_effect_source("as_effect.fx", "float pass = 1;\nfloat4 Technique;\n", as_effect);
  ASSERT_FALSE(e->ok());
  std::string d = e->format_diagnostics(false);
  EXPECT_TRUE(has(d, "as_effect.fx:1:7: error: 'pass' is a reserved word in effects")) << d;
  EXPECT_TRUE(has(d, "as_effect.fx:2:8: error: 'Technique' is a reserved word in effects")) << d;
}

TEST(StandAlone, ErrorsPointIntoTheShaderFile) {
  std::string path = ::testing::TempDir() + "fx9_broken_standalone.hlsl";
  fx9_test::write_file(path, "float4 main(float2 uv : TEXCOORD0) : COLOR\n{\n  return undefined_thing;\n}\n");
  fx::CompileOptions options;
  options.translate.use_cache = false;
  options.standalone = fx::CompileOptions::StandAlone{"ps_3_0", "main"};
  auto r = fx::compile_effect_file(path, options);
  ASSERT_FALSE(r->ok());
  const fx::Diagnostic& d = r->diagnostics.list().at(0);
  EXPECT_EQ(r->sources.file(d.loc.file).path, path);
  EXPECT_EQ(d.loc.line, 3u);
  EXPECT_NE(d.message.find("undefined_thing"), std::string::npos) << d.message;
  options.standalone = fx::CompileOptions::StandAlone{"ps_9_9", "main"};
  auto bad = fx::compile_effect_file(fx9_test::source_path("tests/fx/standalone/blur.hlsl"), options);
  EXPECT_FALSE(bad->ok());
  EXPECT_NE(bad->format_diagnostics(false).find("unknown shader profile 'ps_9_9'"), std::string::npos);
}

}  // namespace

namespace {

TEST(Diagnostics, MisusedFunctionIsAnErrorAtTheUseWithANoteAtTheDeclaration) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  auto r = fx::compile_effect_file(
      fx9_test::source_path("tests/fx/errors/pixel_shader_compiled_as_vertex_shader.fx"), options);
  ASSERT_FALSE(r->ok());
  const auto& list = r->diagnostics.list();
  auto error = std::find_if(list.begin(), list.end(),
                            [](const fx::Diagnostic& d) { return d.severity == fx::Severity::Error; });
  ASSERT_NE(error, list.end());
  EXPECT_EQ(error->loc.line, 7u);
  EXPECT_EQ(error->loc.col, 39u);  // the function name in the compile
  ASSERT_NE(error + 1, list.end());
  EXPECT_EQ((error + 1)->severity, fx::Severity::Note);
  EXPECT_EQ((error + 1)->message, "'PS' declared here");
  EXPECT_EQ((error + 1)->loc.line, 2u);
}

}  // namespace
