// The parameter API: matrices through SetMatrix / SetMatrixTranspose on column_major and
// row_major declarations land as D3D9 uses them; arrays, bools, ints, structs, defaults;
// lookups by name, semantic and annotation; D3DX's call-order rules.
#include <cstring>

#include "render_fixture.h"

namespace {

class Parameters : public fx9_test::RenderTest {};

const char* kEffect = R"(
float4x4 M : WORLD <string UIName = "world";>;
row_major float4x4 R;
float3x3 N;
row_major float4x3 B;
float weights[3] = {0.25, 0.5, 0.25};
bool flag = true;
int count = 3;
float4 tint : COLOR = {1, 0.5, 0.25, 1};
struct Light { float3 dir; float power; };
Light light = { {0, 0, 1}, 2 };
float unset;
string label = "hello";
texture tex;

struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }
float4 PSm(float2 uv : TEXCOORD0) : COLOR { return mul(float4(1, 2, 3, 4), M); }
float4 PSr(float2 uv : TEXCOORD0) : COLOR { return mul(float4(1, 2, 3, 4), R); }
float4 PSn(float2 uv : TEXCOORD0) : COLOR { return float4(mul(float3(1, 2, 3), N), 0); }
float4 PSb(float2 uv : TEXCOORD0) : COLOR { return float4(mul(float4(1, 2, 3, 4), B), 0); }
float4 PSmisc(float2 uv : TEXCOORD0) : COLOR {
  return float4(weights[0] + weights[1] * 10 + weights[2] * 100, flag ? count : -count, light.power, light.dir.z); }
float4 PStint(float2 uv : TEXCOORD0) : COLOR { return tint; }
technique TM { pass { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PSm(); } }
technique TR { pass { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PSr(); } }
technique TN { pass { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PSn(); } }
technique TB { pass { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PSb(); } }
technique Misc < string Purpose = "misc"; > { pass P0 < int Index = 7; > { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PSmisc(); } }
technique Tint { pass { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PStint(); } }
)";

// A D3DXMATRIX with distinct entries: m[r][c] = 10 r + c + 1.
std::array<float, 16> test_matrix() {
  std::array<float, 16> m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[size_t(r * 4 + c)] = float(10 * r + c + 1);
  return m;
}

// Row vector v times the rows x cols top-left part of m (D3DX convention v' = v M).
std::array<float, 4> row_times(const std::array<float, 4>& v, const std::array<float, 16>& m,
                               int rows, int cols) {
  std::array<float, 4> out{};
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) out[size_t(c)] += v[size_t(r)] * m[size_t(r * 4 + c)];
  return out;
}

std::array<float, 16> transpose(const std::array<float, 16>& m) {
  std::array<float, 16> t;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t[size_t(r * 4 + c)] = m[size_t(c * 4 + r)];
  return t;
}

void expect_rgba(const rt::Image& img, const std::array<float, 4>& want, int n = 4) {
  for (int c = 0; c < n; ++c)
    EXPECT_NEAR(img.at(0, 0, uint32_t(c)), want[size_t(c)], 1e-3f) << "channel " << c;
}

TEST_P(Parameters, SetMatrixLandsAsD3D9UsesItOnColumnAndRowMajorDeclarations) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  auto m = test_matrix();
  for (const char* name : {"M", "R"}) {
    rt::Handle h = e->parameter_by_name(rt::kNoHandle, name);
    ASSERT_TRUE(e->set_matrix(h, m.data()).ok);
    rt::Image img = render(*e, 1, 1, rt::Format::A32B32G32R32F, std::string("T") + name);
    expect_rgba(img, row_times({1, 2, 3, 4}, m, 4, 4));
    ASSERT_TRUE(e->set_matrix_transpose(h, m.data()).ok);
    img = render(*e, 1, 1, rt::Format::A32B32G32R32F, std::string("T") + name);
    expect_rgba(img, row_times({1, 2, 3, 4}, transpose(m), 4, 4));
    std::array<float, 16> back;
    ASSERT_TRUE(e->get_matrix_transpose(h, back.data()).ok);
    EXPECT_EQ(back, m);
  }
}

TEST_P(Parameters, SmallerMatricesTakeTheTopLeftOfTheD3DXMatrix) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  auto m = test_matrix();
  ASSERT_TRUE(e->set_matrix(e->parameter_by_name(rt::kNoHandle, "N"), m.data()).ok);
  expect_rgba(render(*e, 1, 1, rt::Format::A32B32G32R32F, "TN"), row_times({1, 2, 3, 0}, m, 3, 3),
              3);
  ASSERT_TRUE(e->set_matrix(e->parameter_by_name(rt::kNoHandle, "B"), m.data()).ok);
  expect_rgba(render(*e, 1, 1, rt::Format::A32B32G32R32F, "TB"), row_times({1, 2, 3, 4}, m, 4, 3),
              3);
}

TEST_P(Parameters, DefaultsArraysBoolsIntsAndStructs) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  // Defaults from initializers: weights (0.25, 0.5, 0.25), flag, count 3, light.power 2.
  expect_rgba(render(*e, 1, 1, rt::Format::A32B32G32R32F, "Misc"), {0.25f + 5 + 25, 3, 2, 1});
  const float w[3] = {1, 2, 3};
  ASSERT_TRUE(e->set_float_array(e->parameter_by_name(rt::kNoHandle, "weights"), w, 3).ok);
  ASSERT_TRUE(e->set_bool(e->parameter_by_name(rt::kNoHandle, "flag"), false).ok);
  ASSERT_TRUE(e->set_int(e->parameter_by_name(rt::kNoHandle, "count"), 5).ok);
  ASSERT_TRUE(e->set_float(e->parameter_by_name(rt::kNoHandle, "light.power"), 4.5f).ok);
  ASSERT_TRUE(e->set_vector(e->parameter_by_name(rt::kNoHandle, "light.dir"), {0, 1, -1, 0}).ok);
  ASSERT_TRUE(e->set_float(e->parameter_by_name(rt::kNoHandle, "weights[1]"), 7).ok);
  expect_rgba(render(*e, 1, 1, rt::Format::A32B32G32R32F, "Misc"), {1 + 70 + 300, -5, 4.5f, -1});
  // D3DX conversions: SetFloat on an int truncates; GetBool of a non-zero int is true.
  rt::Handle count = e->parameter_by_name(rt::kNoHandle, "count");
  ASSERT_TRUE(e->set_float(count, 2.75f).ok);
  int i = 0;
  ASSERT_TRUE(e->get_int(count, i).ok);
  EXPECT_EQ(i, 2);
  bool b = false;
  ASSERT_TRUE(e->get_bool(count, b).ok);
  EXPECT_TRUE(b);
}

// Native d3dx9's Get/Set conversions (as Wine's conformance tests record them): D3DCOLOR packing
// between ints and 3- or 4-component float vectors, scalar-only Bool/Int/Float calls, no
// SetVector on matrices, *Array calls that refuse more values than the parameter holds.
TEST_P(Parameters, ConversionsFollowNativeD3DX) {
  auto e = effect(R"(
float4 colour4; float3 colour3; float2 pair = {1, 2}; int packed; float f; float farr[3];
float4x4 M; struct S { float a; int b; }; S st;
float4 PS() : COLOR { return colour4 + float4(colour3, pair.x) + packed + f + farr[0] + M[0] + st.a; }
technique T { pass { PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  auto h = [&](const char* n) { return e->parameter_by_name(rt::kNoHandle, n); };
  std::array<float, 4> v{};
  // SetInt on a float4 splits 0xAARRGGBB.
  ASSERT_TRUE(e->set_int(h("colour4"), int32_t(0x80FF4000u)).ok);
  ASSERT_TRUE(e->get_vector(h("colour4"), v).ok);
  EXPECT_FLOAT_EQ(v[0], 1.0f);
  EXPECT_FLOAT_EQ(v[1], 64 / 255.0f);
  EXPECT_FLOAT_EQ(v[2], 0.0f);
  EXPECT_FLOAT_EQ(v[3], 128 / 255.0f);
  ASSERT_TRUE(e->set_int(h("colour3"), 0x00FF8000).ok);
  ASSERT_TRUE(e->get_vector(h("colour3"), v).ok);
  EXPECT_FLOAT_EQ(v[1], 128 / 255.0f);
  // GetInt on a float4 packs it, clamped and truncated to 255 steps.
  ASSERT_TRUE(e->set_vector(h("colour4"), {0.5f, 0.25f, 1.5f, -1.0f}).ok);
  int i = 0;
  ASSERT_TRUE(e->get_int(h("colour4"), i).ok);
  EXPECT_EQ(uint32_t(i), 0x007F3FFFu);
  // SetVector / GetVector on an int scalar go through a D3DCOLOR too.
  ASSERT_TRUE(e->set_vector(h("packed"), {1.0f, 0.5f, 0.25f, 1.0f}).ok);
  ASSERT_TRUE(e->get_int(h("packed"), i).ok);
  EXPECT_EQ(uint32_t(i), 0xFFFF7F3Fu);
  ASSERT_TRUE(e->get_vector(h("packed"), v).ok);
  EXPECT_FLOAT_EQ(v[1], 127 / 255.0f);
  // GetVector writes the parameter's components only.
  v = {9, 9, 9, 9};
  ASSERT_TRUE(e->get_vector(h("pair"), v).ok);
  EXPECT_EQ(v, (std::array<float, 4>{1, 2, 9, 9}));
  // What native refuses.
  EXPECT_FALSE(e->set_int(h("pair"), 5).ok);
  EXPECT_FALSE(e->set_float(h("colour4"), 1.0f).ok);
  EXPECT_FALSE(e->set_float(h("farr"), 1.0f).ok);
  EXPECT_FALSE(e->set_bool(h("pair"), true).ok);
  EXPECT_FALSE(e->set_vector(h("M"), {1, 2, 3, 4}).ok);
  EXPECT_FALSE(e->get_vector(h("farr"), v).ok);
  const float four[4] = {1, 2, 3, 4};
  EXPECT_FALSE(e->set_float_array(h("farr"), four, 4).ok);
  EXPECT_TRUE(e->set_float_array(h("farr"), four, 3).ok);
  EXPECT_FALSE(e->set_float_array(h("st"), four, 2).ok);
  EXPECT_TRUE(e->set_float(h("st.a"), 2.0f).ok);
  // GetBool reads the bits: -0.0f is true.
  ASSERT_TRUE(e->set_float(h("f"), -0.0f).ok);
  bool b = false;
  ASSERT_TRUE(e->get_bool(h("f"), b).ok);
  EXPECT_TRUE(b);
  // SetValue / GetValue take a buffer at least the parameter's size.
  float big[8] = {5, 6, 7, 8, 0, 0, 0, 0};
  EXPECT_TRUE(e->set_value(h("colour4"), big, sizeof big).ok);
  EXPECT_FALSE(e->set_value(h("colour4"), big, 8).ok);
  float back[8] = {};
  ASSERT_TRUE(e->get_value(h("colour4"), back, sizeof back).ok);
  EXPECT_EQ(back[3], 8.0f);
  EXPECT_EQ(back[4], 0.0f);
}

// ID3DXEffectPool: `shared` parameters of effects created with one pool are one value.
TEST_P(Parameters, EffectPoolSharesSharedParameters) {
  auto make = [&](const std::string& src, rt::EffectPool& pool, std::string& errors) {
    return rt::Effect::create_from_memory(*renderer_, "pooled.fx", src, fx::CompileOptions{},
                                          errors, &pool);
  };
  const std::string tail = R"(
float4 PS() : COLOR { return tint * gain; }
technique T { pass { PixelShader = compile ps_3_0 PS(); } })";
  rt::EffectPool pool;
  std::string errors;
  auto a = make("shared float4 tint = {1, 0, 0, 1}; float gain = 1;" + tail, pool, errors);
  ASSERT_TRUE(a) << errors;
  auto b = make("shared float4 tint = {0, 1, 0, 1}; float gain = 2;" + tail, pool, errors);
  ASSERT_TRUE(b) << errors;
  EXPECT_EQ(pool.shared_count(), 1u);
  rt::Handle ta = a->parameter_by_name(rt::kNoHandle, "tint");
  rt::Handle tb = b->parameter_by_name(rt::kNoHandle, "tint");
  EXPECT_EQ(b->describe(tb)->flags & rt::kParameterShared, rt::kParameterShared);
  EXPECT_EQ(b->describe(b->parameter_by_name(rt::kNoHandle, "gain"))->flags, 0u);
  std::array<float, 4> v{};
  ASSERT_TRUE(b->get_vector(tb, v).ok);
  EXPECT_EQ(v, (std::array<float, 4>{1, 0, 0, 1}));  // the pool's value, from the first effect
  ASSERT_TRUE(a->set_vector(ta, {0.5f, 0.25f, 0.125f, 0.25f}).ok);
  ASSERT_TRUE(b->get_vector(tb, v).ok);
  EXPECT_EQ(v, (std::array<float, 4>{0.5f, 0.25f, 0.125f, 0.25f}));
  // b draws with the shared value and its own gain.
  rt::Image img = render(*b, 1, 1);
  EXPECT_NEAR(img.at(0, 0, 0), 1.0f, 1e-6);
  EXPECT_NEAR(img.at(0, 0, 2), 0.25f, 1e-6);
  // A shared parameter whose type differs from the pool's is an error.
  auto c = make("shared float tint; float gain;" + tail, pool, errors);
  EXPECT_FALSE(c);
  EXPECT_NE(errors.find("shared parameter 'tint'"), std::string::npos) << errors;
}

TEST_P(Parameters, PassStatesQueriedBackAndIsParameterUsed) {
  auto e = effect(R"(
float4 tint = {1, 1, 1, 1}; float unused_value; bool blend = true; float bias = 0.5;
texture tex; sampler s = sampler_state { Texture = <tex>; }; texture other;
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv) * tint; }
float4 PS2() : COLOR { return 1; }
technique A { pass P { AlphaBlendEnable = (blend); DepthBias = bias * 2; SrcBlend = SrcAlpha;
  BlendFactor = float4(1, 0, 0, 1); MinFilter[1] = Linear; PixelShader = compile ps_3_0 PS(); } }
technique B { pass P { PixelShader = compile ps_3_0 PS2(); } })");
  ASSERT_TRUE(e);
  rt::Handle a = e->technique_by_name("A"), b = e->technique_by_name("B");
  rt::Handle pass = e->pass(a, 0);
  EXPECT_EQ(e->pass_state(pass, "AlphaBlendEnable"), 1u);
  ASSERT_TRUE(e->set_bool(e->parameter_by_name(rt::kNoHandle, "blend"), false).ok);
  EXPECT_EQ(e->pass_state(pass, "alphablendenable"), 0u);  // the parameters' current values
  float one = 1.0f;
  uint32_t one_bits = 0;
  std::memcpy(&one_bits, &one, 4);
  EXPECT_EQ(e->pass_state(pass, "DepthBias"), one_bits);
  EXPECT_EQ(e->pass_state(pass, "SrcBlend"), 5u);            // D3DBLEND_SRCALPHA
  EXPECT_EQ(e->pass_state(pass, "BlendFactor"), 0xFFFF0000u);  // a D3DCOLOR
  EXPECT_EQ(e->pass_state(pass, "MinFilter", 1), 2u);         // D3DTEXF_LINEAR on stage 1
  EXPECT_EQ(e->pass_state(pass, "MinFilter", 0), std::nullopt);
  EXPECT_EQ(e->pass_state(pass, "ZEnable"), std::nullopt);
  auto used = [&](const char* n, rt::Handle t) {
    return e->is_parameter_used(e->parameter_by_name(rt::kNoHandle, n), t);
  };
  EXPECT_TRUE(used("tint", a));
  EXPECT_FALSE(used("tint", b));
  EXPECT_TRUE(used("tex", a));  // through the sampler PS reads
  EXPECT_TRUE(used("s", a));
  EXPECT_FALSE(used("other", a));
  EXPECT_TRUE(used("blend", a));  // a state expression
  EXPECT_TRUE(used("bias", a));
  EXPECT_FALSE(used("unused_value", a));
}

TEST_P(Parameters, LookupsByNameSemanticAndAnnotation) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  rt::Handle m = e->parameter_by_name(rt::kNoHandle, "M");
  EXPECT_EQ(e->parameter_by_semantic(rt::kNoHandle, "world"), m);
  EXPECT_EQ(e->parameter_by_annotation("UIName", "world"), m);
  EXPECT_EQ(e->parameter_by_name(rt::kNoHandle, "nope"), rt::kNoHandle);
  EXPECT_EQ(e->parameter_by_name(rt::kNoHandle, "weights[3]"), rt::kNoHandle);
  rt::Handle light = e->parameter_by_name(rt::kNoHandle, "light");
  EXPECT_EQ(e->parameter_by_name(light, "power"),
            e->parameter_by_name(rt::kNoHandle, "light.power"));
  auto d = e->describe(m);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->cls, rt::ParameterClass::MatrixColumns);
  EXPECT_EQ(e->describe(e->parameter_by_name(rt::kNoHandle, "R"))->cls,
            rt::ParameterClass::MatrixRows);
  EXPECT_EQ(e->describe(light)->members, 2u);
  EXPECT_EQ(e->describe(e->parameter_by_name(rt::kNoHandle, "weights"))->elements, 3u);
  auto a = e->annotation(m, "UIName");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->string, "world");
  rt::Handle misc = e->technique_by_name("Misc");
  EXPECT_EQ(e->annotation(misc, "Purpose")->string, "misc");
  EXPECT_EQ(e->annotation(e->pass(misc, 0), "Index")->numbers, std::vector<float>{7});
  std::string label;
  ASSERT_TRUE(e->get_string(e->parameter_by_name(rt::kNoHandle, "label"), label).ok);
  EXPECT_EQ(label, "hello");
  EXPECT_FALSE(e->set_float(e->parameter_by_name(rt::kNoHandle, "tex"), 1.0f).ok);
  EXPECT_FALSE(e->set_matrix(e->parameter_by_name(rt::kNoHandle, "tint"), test_matrix().data()).ok);
}

TEST_P(Parameters, CallOrderFollowsD3DX) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  uint32_t passes = 0;
  EXPECT_FALSE(e->begin_pass(0).ok) << "BeginPass without Begin";
  EXPECT_FALSE(e->end().ok) << "End without Begin";
  EXPECT_FALSE(e->commit_changes().ok);
  ASSERT_TRUE(e->set_technique(e->technique_by_name("Tint")).ok);
  ASSERT_TRUE(e->begin(&passes).ok);
  EXPECT_EQ(passes, 1u);
  EXPECT_FALSE(e->begin(&passes).ok) << "a second Begin";
  EXPECT_FALSE(e->set_technique(e->technique_by_name("Misc")).ok) << "SetTechnique inside Begin";
  EXPECT_FALSE(e->begin_pass(1).ok) << "a pass that does not exist";
  EXPECT_FALSE(e->end_pass().ok) << "EndPass without BeginPass";
  ASSERT_TRUE(e->begin_pass(0).ok);
  EXPECT_FALSE(e->begin_pass(0).ok) << "nested BeginPass";
  EXPECT_FALSE(e->end().ok) << "End inside a pass";
  ASSERT_TRUE(e->end_pass().ok);
  ASSERT_TRUE(e->end().ok);
}

TEST_P(Parameters, ChangesInsideAPassNeedCommitChanges) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  rt::Texture target(*device_, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, 1, 1);
  ASSERT_EQ(renderer_->set_render_target(0, &target), "");
  ASSERT_TRUE(e->set_technique(e->technique_by_name("Tint")).ok);
  rt::Handle tint = e->parameter_by_name(rt::kNoHandle, "tint");
  uint32_t passes;
  ASSERT_TRUE(e->begin(&passes).ok);
  ASSERT_TRUE(e->begin_pass(0).ok);
  ASSERT_TRUE(e->set_vector(tint, {0, 0, 1, 1}).ok);
  ASSERT_TRUE(e->draw_quad().ok);
  EXPECT_FLOAT_EQ(renderer_->read_target(0).at(0, 0, 0), 1.0f) << "not committed yet: the old tint";
  ASSERT_TRUE(e->commit_changes().ok);
  ASSERT_TRUE(e->draw_quad().ok);
  EXPECT_FLOAT_EQ(renderer_->read_target(0).at(0, 0, 2), 1.0f);
  EXPECT_FLOAT_EQ(renderer_->read_target(0).at(0, 0, 0), 0.0f);
  ASSERT_TRUE(e->end_pass().ok);
  ASSERT_TRUE(e->end().ok);
}

TEST_P(Parameters, TechniqueValidation) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->technique_count(), 6u);
  EXPECT_EQ(e->find_next_valid_technique(), e->technique(0));
  EXPECT_EQ(e->find_next_valid_technique(e->technique(4)), e->technique(5));
  EXPECT_EQ(e->find_next_valid_technique(e->technique(5)), rt::kNoHandle);
  EXPECT_TRUE(e->validate_technique(e->technique_by_name("Misc")).ok);
  EXPECT_FALSE(e->validate_technique(rt::kNoHandle).ok);
}

INSTANTIATE_TEST_SUITE_P(Devices, Parameters,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
