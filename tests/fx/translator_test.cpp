// Translation without a GL context: the GLSL is checked by glslang's GLSL front end and by
// what it must contain; reflection against hand-computed std140/HLSL layouts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fixtures.h"
#include "fx/effect_compiler.h"
#include "glsl_check.h"

namespace {

struct Translated {
  std::unique_ptr<fx::CompiledEffect> result;
  const fx::PassProgram& pass(size_t t = 0, size_t p = 0) const {
    return *result->techniques.at(t).passes.at(p);
  }
};

Translated translate(const std::string& source, fx::CompileOptions options = {}) {
  Translated t;
  t.result = fx::compile_effect_source("t.fx", source, options);
  return t;
}

void expect_links(const fx::PassProgram& p) {
  EXPECT_EQ(fx9_test::check_glsl_program(p.vertex.glsl, p.pixel.glsl), "")
      << p.vertex.glsl << p.pixel.glsl;
}

const char* kQuad = R"(
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }
texture tex; sampler s = sampler_state { Texture = <tex>; };
)";

TEST(Translator, CompileArgumentsBindUniformParameters) {
  auto t = translate(std::string(kQuad) + R"(
    float gain = 2;
    float4 PS(float2 uv : TEXCOORD0, uniform float k, uniform float bias) : COLOR {
      return tex2D(s, uv) * k + bias; }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(gain, 0.25); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  const auto& p = t.pass();
  EXPECT_NE(p.pixel.glsl.find("gain"), std::string::npos);
  EXPECT_NE(p.pixel.glsl.find("0.25"), std::string::npos);
  // The uniform parameters did not become block members.
  EXPECT_EQ(p.pixel.glsl.find(" k;"), std::string::npos);
  expect_links(p);
}

TEST(Translator, VaryingsLinkBySemanticWhateverTheirOrderAndWidth) {
  auto t = translate(std::string(kQuad) + R"(
    struct VS2 { float4 pos : POSITION; float3 n : NORMAL; float4 c : COLOR0; float2 uv : TEXCOORD0; };
    VS2 VSb(float4 p : POSITION) { VS2 o; o.pos = p; o.n = p.xyz; o.c = p; o.uv = p.xy; return o; }
    struct PSIn { float2 uv : TEXCOORD0; float4 c : COLOR0; float n : NORMAL; };
    float4 PS(PSIn i) : COLOR { return i.c * i.n + float4(i.uv, 0, 0); }
    technique T { pass P { VertexShader = compile vs_3_0 VSb(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  const auto& p = t.pass();
  EXPECT_NE(p.vertex.glsl.find("out vec4 v_NORMAL0;"), std::string::npos) << p.vertex.glsl;
  EXPECT_NE(p.pixel.glsl.find("in vec4 v_NORMAL0;"), std::string::npos) << p.pixel.glsl;
  EXPECT_NE(p.pixel.glsl.find("centroid in vec4 v_COLOR0;"), std::string::npos) << p.pixel.glsl;
  EXPECT_EQ(p.pixel.glsl.find("layout(location = 0) in"), std::string::npos);
  expect_links(p);
}

TEST(Translator, PassWithoutVertexShaderGetsPretransformedQuadStage) {
  auto t = translate(std::string(kQuad) + R"(
    float4 PS(float2 uv : TEXCOORD0, float4 c : COLOR1) : COLOR { return tex2D(s, uv) * c; }
    technique T { pass P { VertexShader = NULL; PixelShader = compile ps_2_0 PS(); }
                  pass Q { PixelShader = compile ps_2_0 PS(); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  for (size_t i = 0; i < 2; ++i) {
    const auto& p = t.pass(0, i);
    EXPECT_TRUE(p.generated_vertex);
    EXPECT_EQ(p.vertex.profile, "generated");
    ASSERT_EQ(p.vertex.reflection.inputs.size(), 3u);
    EXPECT_EQ(p.vertex.reflection.inputs[0].semantic, "POSITION0");
    EXPECT_EQ(p.vertex.reflection.inputs[1].semantic, "TEXCOORD0");
    EXPECT_EQ(p.vertex.reflection.inputs[2].semantic, "COLOR1");
    expect_links(p);
  }
}

TEST(Translator, VposVfaceDepthAndMultipleRenderTargets) {
  auto t = translate(std::string(kQuad) + R"(
    struct PSOut { float4 a : COLOR0; float4 b : COLOR1; float d : DEPTH; };
    PSOut PS(float2 vpos : VPOS, float face : VFACE, float2 uv : TEXCOORD0) {
      PSOut o; o.a = float4(vpos, face, 1); o.b = tex2D(s, uv); o.d = 0.5; return o; }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  const auto& p = t.pass();
  const std::string& g = p.pixel.glsl;
  EXPECT_NE(g.find("gl_FragCoord.xy - vec2(0.5)"), std::string::npos) << g;
  EXPECT_NE(g.find("gl_FrontFacing"), std::string::npos);
  EXPECT_NE(g.find("-1.0"), std::string::npos);
  EXPECT_NE(g.find("gl_FragDepth"), std::string::npos);
  EXPECT_NE(g.find("layout(location = 1) out vec4 fx9_Color1;"), std::string::npos);
  EXPECT_EQ(p.pixel.reflection.color_outputs, (std::vector<uint32_t>{0, 1}));
  EXPECT_TRUE(p.pixel.reflection.writes_depth);
  expect_links(p);
}

TEST(Translator, ATechniqueLessShaderFileCompilesItsMainAsPs30) {
  fx::CompileOptions options;
  const std::string file = fx9_test::source_path("tests/fx/standalone/blur.hlsl");
  auto shader = fx::compile_effect_file(file, options);
  ASSERT_TRUE(shader->ok()) << shader->format_diagnostics();
  auto as_shader = fx::standalone_main_options(*shader, options);
  ASSERT_TRUE(as_shader && as_shader->standalone);
  EXPECT_EQ(as_shader->standalone->profile, "ps_3_0");
  EXPECT_EQ(as_shader->standalone->entry, "main");
  auto again = fx::compile_effect_file(file, *as_shader);
  ASSERT_TRUE(again->ok()) << again->format_diagnostics();
  EXPECT_EQ(again->techniques.size(), 1u);
  // Not for an effect with a technique, a file without main(), or a stand-alone compile.
  EXPECT_FALSE(fx::standalone_main_options(*again, *as_shader));
  auto effect = translate(std::string(kQuad) +
                          "technique T { pass P { VertexShader = compile vs_3_0 VS(); } }");
  EXPECT_FALSE(fx::standalone_main_options(*effect.result, options));
  auto no_main =
      fx::compile_effect_source("n.fx", "float4 other() : COLOR { return 1; }\n", options);
  EXPECT_FALSE(fx::standalone_main_options(*no_main, options));
}

TEST(Translator, CentroidSemanticSuffixReadsThePlainVarying) {
  // ps_2_0+ `TEXCOORD0_centroid` is TEXCOORD0 sampled at the centroid; vertex shaders write the
  // plain semantic (D3D9 has no _centroid on outputs).
  auto t = translate(R"(
    void VS(float4 p : POSITION, float2 t : TEXCOORD0, out float4 op : POSITION, out float2 ot : TEXCOORD0)
    { op = p; ot = t; }
    float4 PS(float2 t : TEXCOORD0_centroid) : COLOR { return float4(t, 0, 1); }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  EXPECT_EQ(t.result->format_diagnostics().find("does not write"), std::string::npos)
      << t.result->format_diagnostics();
  const auto& p = t.pass();
  EXPECT_NE(p.pixel.glsl.find("centroid in vec4 v_TEXCOORD0;"), std::string::npos) << p.pixel.glsl;
  expect_links(p);
}

TEST(Translator, MmdVertexIndexIsTheDrawsVertexNumber) {
  // MikuMikuEffect's `int id : _INDEX`: no vertex attribute, the vertex's number in the draw.
  auto t = translate(R"(
    struct VO { float4 pos : POSITION; float4 col : COLOR0; };
    VO VS(float4 p : POSITION, int id : _INDEX) { VO o; o.pos = p; o.col = id / 97.0; return o; }
    float4 PS(float4 c : COLOR0) : COLOR { return c; }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  const auto& p = t.pass();
  EXPECT_NE(p.vertex.glsl.find("gl_VertexID"), std::string::npos) << p.vertex.glsl;
  ASSERT_EQ(p.vertex.reflection.inputs.size(), 1u);  // POSITION only
  EXPECT_EQ(p.vertex.reflection.inputs[0].semantic, "POSITION0");
  expect_links(p);
}

TEST(Translator, Vs2ColorOutputsSaturateVs3DoNot) {
  std::string src = std::string(kQuad) + R"(
    struct O { float4 pos : POSITION; float4 c : COLOR0; };
    O VSc(float4 p : POSITION) { O o; o.pos = p; o.c = p * 4; return o; }
    float4 PS(float4 c : COLOR0) : COLOR { return c; }
    technique T2 { pass P { VertexShader = compile vs_2_0 VSc(); PixelShader = compile ps_2_0 PS(); } }
    technique T3 { pass P { VertexShader = compile vs_3_0 VSc(); PixelShader = compile ps_3_0 PS(); } })";
  auto t = translate(src);
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  EXPECT_NE(t.pass(0).vertex.glsl.find("clamp("), std::string::npos) << t.pass(0).vertex.glsl;
  EXPECT_EQ(t.pass(1).vertex.glsl.find("clamp("), std::string::npos) << t.pass(1).vertex.glsl;
}

TEST(Translator, PixelOffsetAndAlphaTestCanBeSwitchedOff) {
  std::string src = std::string(kQuad) +
                    "float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }\n"
                    "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = "
                    "compile ps_3_0 PS(); } }";
  auto on = translate(src);
  ASSERT_TRUE(on.result->ok());
  EXPECT_NE(on.pass().vertex.glsl.find("fx9_RenderTargetSize"), std::string::npos);
  EXPECT_NE(on.pass().pixel.glsl.find("discard"), std::string::npos);
  fx::CompileOptions o;
  o.translate.d3d9_pixel_offset = false;
  o.translate.alpha_test = false;
  auto off = translate(src, o);
  ASSERT_TRUE(off.result->ok());
  EXPECT_EQ(off.pass().vertex.glsl.find("fx9_RenderTargetSize.z"), std::string::npos);
  EXPECT_EQ(off.pass().pixel.glsl.find("discard"), std::string::npos);
}

const fx::UniformField* field(const fx::StageReflection& r, const std::string& name) {
  for (const auto& f : r.globals.fields)
    if (f.name == name) return &f;
  return nullptr;
}

TEST(Translator, ReflectionFollowsHlslPackingAndMatrixMajorness) {
  auto t = translate(std::string(kQuad) + R"(
    float4x4 World; row_major float4x4 ViewRM; float3x3 Rot; float scalars[3]; bool flag; int count;
    float2 pair; float tail;
    float4 PS(float2 uv : TEXCOORD0) : COLOR {
      return mul(float4(uv, 0, 1), World) + mul(float4(uv, 0, 1), ViewRM) + float4(mul(float3(uv, 1), Rot), 0)
             + scalars[2] + (flag ? count : 0) + float4(pair, tail, 0) + tex2D(s, uv); }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  const fx::StageReflection& r = t.pass().pixel.reflection;
  ASSERT_TRUE(r.has_globals);
  EXPECT_EQ(r.globals.binding, 1u);
  const auto* w = field(r, "World");
  const auto* v = field(r, "ViewRM");
  const auto* rot = field(r, "Rot");
  ASSERT_TRUE(w && v && rot);
  // fx9_AlphaTest takes register 0; then each 4x4 matrix four registers.
  EXPECT_EQ(w->offset, 16u);
  EXPECT_EQ(v->offset, 80u);
  EXPECT_TRUE(w->is_matrix);
  EXPECT_EQ(w->matrix_stride, 16u);
  // HLSL column_major (default) is GL row_major in the block, and the other way round.
  EXPECT_TRUE(w->row_major);
  EXPECT_FALSE(v->row_major);
  EXPECT_EQ(rot->rows, 3u);
  EXPECT_EQ(rot->cols, 3u);
  EXPECT_EQ(rot->offset, 144u);
  const auto* sc = field(r, "scalars");
  EXPECT_EQ(sc->array_size, 3u);
  EXPECT_EQ(sc->array_stride, 16u);  // one register per array element, as in D3D9
  EXPECT_EQ(field(r, "flag")->scalar, fx::ScalarKind::Bool);
  EXPECT_EQ(field(r, "count")->scalar, fx::ScalarKind::Int);
  // float2 + float packs into one register.
  EXPECT_EQ(field(r, "tail")->offset, field(r, "pair")->offset + 8);
  EXPECT_TRUE(field(r, "fx9_AlphaTest")->internal);
  ASSERT_EQ(r.samplers.size(), 1u);
  EXPECT_EQ(r.samplers[0].name, "s");
}

TEST(Translator, WrittenGlobalsBecomeStaticCopies) {
  auto t = translate(std::string(kQuad) + R"(
    float3 accum;
    float4 PS(float2 uv : TEXCOORD0) : COLOR { accum.x += uv.x; accum *= 2; return float4(accum, 1); }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  EXPECT_TRUE(field(t.pass().pixel.reflection, "accum")) << "reflection keeps the parameter's name";
}

TEST(Translator, MultiComponentMatrixSwizzlesAreRewritten) {
  auto t = translate(std::string(kQuad) + R"(
    float4x4 M;
    float4 PS(float2 uv : TEXCOORD0) : COLOR { float3 a = M._m00_m11_m22; float2 b = M._11_12; return float4(a, b.x + b.y); }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  expect_links(t.pass());
}

TEST(Translator, ShaderArraysAreIndexedByParameters) {
  std::string src = std::string(kQuad) + R"(
    int NumBones = 2;
    float4 PSk(float2 uv : TEXCOORD0, uniform float k) : COLOR { return k; }
    PixelShader psArray[3] = { compile ps_2_0 PSk(1.0), compile ps_2_0 PSk(2.0), compile ps_2_0 PSk(3.0) };
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = (psArray[NumBones - 1]); } })";
  auto t = translate(src);
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  EXPECT_NE(t.pass().pixel.glsl.find("vec4(2.0)"), std::string::npos) << t.pass().pixel.glsl;
  fx::CompileOptions o;
  o.translate.parameter_value = [](const std::string& n) -> std::optional<double> {
    return n == "NumBones" ? std::optional<double>(3) : std::nullopt;
  };
  auto t3 = translate(src, o);
  ASSERT_TRUE(t3.result->ok()) << t3.result->format_diagnostics();
  EXPECT_NE(t3.pass().pixel.glsl.find("vec4(3.0)"), std::string::npos) << t3.pass().pixel.glsl;
}

TEST(Translator, UnwrittenVaryingsReadZeroWithAWarning) {
  auto t = translate(std::string(kQuad) + R"(
    float4 PS(float2 uv : TEXCOORD0, float4 extra : TEXCOORD3) : COLOR { return tex2D(s, uv) + extra; }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(t.result->ok()) << t.result->format_diagnostics();
  ASSERT_FALSE(t.result->diagnostics.empty());
  EXPECT_EQ(t.result->diagnostics.list()[0].severity, fx::Severity::Warning);
  EXPECT_NE(t.result->diagnostics.list()[0].message.find("TEXCOORD3"), std::string::npos);
  expect_links(t.pass());
}

TEST(Translator, SecondLoadComesFromTheCache) {
  fx::clear_translation_cache();
  std::string src = std::string(kQuad) +
                    "float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv) * 3; }\n"
                    "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = "
                    "compile ps_3_0 PS(); } }";
  auto first = translate(src);
  ASSERT_TRUE(first.result->ok());
  EXPECT_FALSE(first.pass().pixel.from_cache);
  auto stats = fx::translation_cache_stats();
  EXPECT_EQ(stats.misses, 2u);
  auto second = translate(src);
  EXPECT_TRUE(second.pass().vertex.from_cache);
  EXPECT_TRUE(second.pass().pixel.from_cache);
  EXPECT_EQ(second.pass().pixel.glsl, first.pass().pixel.glsl);
  EXPECT_EQ(fx::translation_cache_stats().hits, 2u);
  // A different compile argument is a different program.
  auto other = translate(src +
                         "\ntechnique U { pass P { VertexShader = compile vs_3_0 VS(); PixelShader "
                         "= compile ps_2_0 PS(); } }");
  EXPECT_TRUE(other.pass(1).pixel.from_cache)
      << "same HLSL, other profile name: cached (profile does not change code)";
  fx::CompileOptions nocache;
  nocache.translate.use_cache = false;
  auto fresh = translate(src, nocache);
  EXPECT_FALSE(fresh.pass().pixel.from_cache);
}

TEST(Translator, OnDiskCacheServesASecondProcessAndAChangedIncludeMisses) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("fx9_disk_cache_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "src");
  auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  write(dir / "src" / "tint.fxh", "float4 tint(float4 c) { return c * 0.5; }\n");
  write(dir / "src" / "a.fx", std::string("#include \"tint.fxh\"\n") + kQuad +
                                  "float4 PS(float2 uv : TEXCOORD0) : COLOR { return tint(tex2D(s, uv)); }\n"
                                  "technique T { pass P { VertexShader = compile vs_3_0 VS(); "
                                  "PixelShader = compile ps_3_0 PS(); } }");
  fx::CompileOptions options;
  options.translate.disk_cache_dir = (dir / "cache").string();
  auto run = [&] {
    fx::clear_translation_cache();  // as a new process starts: only the disk remembers
    auto r = fx::compile_effect_file((dir / "src" / "a.fx").string(), options);
    EXPECT_TRUE(r->ok()) << r->format_diagnostics();
    return r;
  };
  auto first = run();
  EXPECT_EQ(fx::translation_cache_stats().misses, 2u);
  EXPECT_EQ(fx::translation_cache_stats().disk_writes, 2u);
  auto second = run();
  EXPECT_EQ(fx::translation_cache_stats().misses, 0u) << "the second run compiles nothing";
  EXPECT_EQ(fx::translation_cache_stats().disk_hits, 2u);
  EXPECT_EQ(second->techniques[0].passes[0]->pixel.glsl, first->techniques[0].passes[0]->pixel.glsl);
  // A changed include changes the pixel stage (a miss); the vertex stage is unchanged.
  write(dir / "src" / "tint.fxh", "float4 tint(float4 c) { return c * 0.25; }\n");
  auto third = run();
  EXPECT_EQ(fx::translation_cache_stats().misses, 1u);
  EXPECT_NE(third->techniques[0].passes[0]->pixel.glsl, first->techniques[0].passes[0]->pixel.glsl);
  // A damaged entry is a miss, not an error.
  for (const auto& e : fs::directory_iterator(dir / "cache")) write(e.path(), "{not json");
  auto fourth = run();
  EXPECT_EQ(fx::translation_cache_stats().misses, 2u);
  fx::clear_translation_cache();
  fs::remove_all(dir);
}

TEST(Translator, HlslErrorsPointAtTheUsersLine) {
  auto t = translate(std::string(kQuad) +  // kQuad is 4 lines after its leading newline
                     "float4 PS(float2 uv : TEXCOORD0) : COLOR {\n"
                     "  float4 c = tex2D(s, uv);\n"
                     "  return c * brightnes;\n"
                     "}\n"
                     "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = "
                     "compile ps_3_0 PS(); } }");
  ASSERT_FALSE(t.result->ok());
  const fx::Diagnostic& d = t.result->diagnostics.list()[0];
  EXPECT_EQ(d.loc.line, 7u) << t.result->format_diagnostics();
  EXPECT_EQ(d.loc.col, 14u);
  EXPECT_NE(d.message.find("brightnes"), std::string::npos);
  EXPECT_NE(d.message.find("unknown variable"), std::string::npos);
}

TEST(Translator, AGlslangCrashIsAnErrorAndTheNextCompileWorks) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  auto crash = translate(std::string(kQuad) +
                             "float4 PS(float2 uv : TEXCOORD0) : COLOR { return 2 * tex2D(s, uv) ++ + 1; }\n"
                             "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }",
                         options);
  ASSERT_FALSE(crash.result->ok());
  EXPECT_NE(crash.result->diagnostics.list()[0].message.find("crashed"), std::string::npos);
  auto fine = translate(std::string(kQuad) +
                            "float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv) * 2; }\n"
                            "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }",
                        options);
  EXPECT_TRUE(fine.result->ok()) << fine.result->format_diagnostics();
}

TEST(Translator, UnreachableBrokenHelpersDoNotMatter) {
  // fxc compiles only what the entry reaches; so does fx9.
  auto t = translate(std::string(kQuad) +
                     "float broken() { return undefined_symbol; }\n"
                     "float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }\n"
                     "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = "
                     "compile ps_3_0 PS(); } }");
  EXPECT_TRUE(t.result->ok()) << t.result->format_diagnostics();
}

// TranslateOptions::hlsl_only (the front-end fuzzer's and the assembly goldens' seam): every
// pass gets its HLSL, glslang never runs, so what only glslang would refuse passes.
TEST(Translator, HlslOnlyStopsBeforeGlslang) {
  const char* src = "float4 PS(float2 uv : TEXCOORD0) : COLOR { return not_declared_anywhere(uv); }\n"
                    "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }";
  fx::CompileOptions options;
  options.translate.use_cache = false;
  options.translate.hlsl_only = true;
  auto front = fx::compile_effect_source("hlsl_only.fx", src, options);
  ASSERT_TRUE(front->ok()) << front->format_diagnostics();
  const fx::PassProgram& p = *front->techniques.at(0).passes.at(0);
  EXPECT_NE(p.pixel.hlsl.find("not_declared_anywhere"), std::string::npos) << p.pixel.hlsl;
  EXPECT_FALSE(p.vertex.hlsl.empty());
  EXPECT_TRUE(p.pixel.glsl.empty());
  EXPECT_TRUE(p.vertex.glsl.empty());
  options.translate.hlsl_only = false;
  auto whole = fx::compile_effect_source("hlsl_only.fx", src, options);
  EXPECT_FALSE(whole->ok());
}

}  // namespace
