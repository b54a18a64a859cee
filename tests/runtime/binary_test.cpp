// Compiled shaders and effects run like their source (rt::Effect::create_from_memory takes the
// bytes, as D3DXCreateEffect does): a ps_2_0 bytecode shader whose constant table names its
// register draws what the HLSL it came from draws, with SetVector reaching the register; a
// float4x4 constant of either matrix class (column_major, row_major) reads SetMatrix's values as
// its source does; Wine's
// fx_2_0 blob of a known source draws what that source draws. Both devices; the pictures are
// compared exactly (1e-6: the same generated HLSL, or the same arithmetic, on the same device).
#include <cstring>
#include <string>
#include <vector>

#include "fixtures.h"
#include "fx/preprocessor.h"
#include "render_fixture.h"

namespace {

using fx9_test::RenderTest;

std::string bytes_of(const std::vector<uint32_t>& words) {
  std::string b(words.size() * 4, '\0');
  std::memcpy(b.data(), words.data(), b.size());
  return b;
}

// ps_2_0 `float4 Tint; float4 main() : COLOR { return Tint * 0.5; }` as fxc lays it out: Tint at
// c2 (named by the CTAB comment), 0.5 a def constant.
std::string tint_shader() {
  std::vector<uint8_t> t;
  auto put32 = [&](uint32_t v) { for (int i = 0; i < 4; ++i) t.push_back(uint8_t(v >> (8 * i))); };
  auto put16 = [&](uint16_t v) { t.push_back(uint8_t(v)); t.push_back(uint8_t(v >> 8)); };
  put32(28); put32(0); put32(0xffff0200); put32(1); put32(28); put32(0); put32(0);
  // constant info at 28: name 48, float4 set, c2, 1 register, type 56, no default
  put32(48); put16(2); put16(2); put16(1); put16(0); put32(56); put32(0);
  for (char c : std::string("Tint")) t.push_back(uint8_t(c));
  for (int i = 0; i < 4; ++i) t.push_back(0);
  put16(1); put16(3); put16(1); put16(4); put16(1); put16(0); put32(0);  // float4
  std::vector<uint32_t> w = {0xffff0200, 0xfffe | uint32_t(1 + t.size() / 4) << 16, 0x42415443};
  for (size_t i = 0; i < t.size(); i += 4)
    w.push_back(uint32_t(t[i]) | t[i + 1] << 8 | t[i + 2] << 16 | uint32_t(t[i + 3]) << 24);
  for (uint32_t x : {0x05000051u, 0xa00f0000u, 0x3f000000u, 0x3f000000u, 0x3f000000u, 0x3f000000u,  // def c0, 0.5 x4
                     0x03000005u, 0x800f0000u, 0xa0e40002u, 0xa0e40000u,                            // mul r0, c2, c0
                     0x02000001u, 0x800f0800u, 0x80e40000u, 0x0000ffffu})                           // mov oC0, r0
    w.push_back(x);
  return bytes_of(w);
}

// ps_2_0 `float4x4 M; float4 main() : COLOR { return mul(float4(0.1, 0.2, 0.3, 0.4), M); }` as
// fxc writes it for each matrix class: column_major (CTAB class MATRIX_COLUMNS: register j holds
// column j, dp4 per component) or row_major (MATRIX_ROWS: register j holds row j, mul + mad).
std::string matrix_shader(bool row_major) {
  std::vector<uint8_t> t;
  auto put32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) t.push_back(uint8_t(v >> (8 * i)));
  };
  auto put16 = [&](uint16_t v) {
    t.push_back(uint8_t(v));
    t.push_back(uint8_t(v >> 8));
  };
  put32(28);
  put32(0);
  put32(0xffff0200);
  put32(1);
  put32(28);
  put32(0);
  put32(0);
  // constant info at 28: name 48, float4 set, c0, 4 registers, type 56, no default
  put32(48);
  put16(2);
  put16(0);
  put16(4);
  put16(0);
  put32(56);
  put32(0);
  for (char c : std::string("M\0\0\0\0\0\0\0", 8)) t.push_back(uint8_t(c));
  put16(row_major ? 2 : 3);
  put16(3);
  put16(4);
  put16(4);
  put16(1);
  put16(0);
  put32(0);  // float4x4
  std::vector<uint32_t> w = {0xffff0200, 0xfffe | uint32_t(1 + t.size() / 4) << 16, 0x42415443};
  for (size_t i = 0; i < t.size(); i += 4)
    w.push_back(uint32_t(t[i]) | t[i + 1] << 8 | t[i + 2] << 16 | uint32_t(t[i + 3]) << 24);
  for (uint32_t x : {0x05000051u, 0xa00f0004u, 0x3dcccccdu, 0x3e4ccccdu, 0x3e99999au, 0x3ecccccdu})
    w.push_back(x);  // def c4, 0.1, 0.2, 0.3, 0.4
  if (row_major) {
    for (uint32_t x :
         {0x03000005u, 0x800f0000u, 0xa0000004u, 0xa0e40000u,                // mul r0, c4.x, c0
          0x04000004u, 0x800f0000u, 0xa0550004u, 0xa0e40001u, 0x80e40000u,   // mad r0, c4.y, c1, r0
          0x04000004u, 0x800f0000u, 0xa0aa0004u, 0xa0e40002u, 0x80e40000u,   // mad r0, c4.z, c2, r0
          0x04000004u, 0x800f0000u, 0xa0ff0004u, 0xa0e40003u, 0x80e40000u})  // mad r0, c4.w, c3, r0
      w.push_back(x);
  } else {
    for (uint32_t k = 0; k < 4; ++k)  // dp4 r0.<k>, c4, c<k>
      for (uint32_t x : {0x03000009u, 0x80000000u | (1u << (16 + k)), 0xa0e40004u, 0xa0e40000u | k})
        w.push_back(x);
  }
  for (uint32_t x : {0x02000001u, 0x800f0800u, 0x80e40000u, 0x0000ffffu})
    w.push_back(x);  // mov oC0, r0
  return bytes_of(w);
}

class Binary : public RenderTest {};

TEST_P(Binary, MatrixConstantsReadTheirRegistersByClass) {
  const char* body =
      "M;\nfloat4 main() : COLOR { return mul(float4(0.1, 0.2, 0.3, 0.4), M); }\n"
      "technique T { pass P { PixelShader = compile ps_2_0 main(); } }";
  auto column_source = effect(std::string("float4x4 ") + body);
  auto row_source = effect(std::string("row_major float4x4 ") + body);
  auto column_binary = effect(matrix_shader(false)), row_binary = effect(matrix_shader(true));
  ASSERT_TRUE(column_source && row_source && column_binary && row_binary);
  float m[16];
  for (int i = 0; i < 16; ++i) m[i] = float(i) / 40;  // D3DX order: m[row * 4 + column]
  float want[4] = {0, 0, 0, 0};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) want[c] += 0.1f * float(r + 1) * m[r * 4 + c];
  int n = 0;
  for (rt::Effect* e :
       {column_source.get(), row_source.get(), column_binary.get(), row_binary.get()}) {
    SCOPED_TRACE(n++);
    ASSERT_TRUE(e->set_matrix(e->parameter_by_name(rt::kNoHandle, "M"), m).ok);
    rt::Image got = render(*e, 4, 4);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got.at(1, 1, c), want[c], 1e-6f) << "component " << c;
  }
}

TEST_P(Binary, BytecodeShaderReadsItsNamedConstant) {
  auto source = effect("float4 Tint;\nfloat4 main() : COLOR { return Tint * 0.5; }\n"
                       "technique T { pass P { PixelShader = compile ps_2_0 main(); } }");
  auto binary = effect(tint_shader());
  ASSERT_TRUE(source && binary);
  for (rt::Effect* e : {source.get(), binary.get()}) {
    rt::Handle h = e->parameter_by_name(rt::kNoHandle, "Tint");
    ASSERT_NE(h, rt::kNoHandle);
    ASSERT_TRUE(e->set_vector(h, {0.2f, 0.4f, 0.6f, 0.8f}).ok);
  }
  rt::Image want = render(*source, 8, 8), got = render(*binary, 8, 8);
  EXPECT_NEAR(got.at(3, 3, 0), 0.1f, 1e-6f);
  EXPECT_NEAR(got.at(3, 3, 3), 0.4f, 1e-6f);
  EXPECT_EQ(fx9_test::compare_images(got, want, 1e-6f, 0.0f, "binary_tint_" + fx9_test::device_name({GetParam(), 0})), "");
}

TEST_P(Binary, WinesCompiledEffectDrawsAsItsSource) {
  auto blob = fx::read_text_file(fx9_test::source_path("tests/fx/binary/wine_shared_parameters.fxo"));
  ASSERT_TRUE(blob);
  auto binary = effect(*blob);
  auto source = effect(R"(struct test_struct { float3 v1_2; float fv_2; float4 v2_2; };
shared float arr2[1];
shared test_struct ts2[2] = {{{0, 0, 0}, 0, {0, 0, 0, 0}}, {{1, 2, 3}, 4, {5, 6, 7, 8}}};
struct VS_OUTPUT { float4 Position : POSITION; };
VS_OUTPUT RenderSceneVS(float4 vPos : POSITION)
{ VS_OUTPUT Output; Output.Position = arr2[0] * vPos; return Output; }
shared vertexshader vs_arr2[2] = {compile vs_3_0 RenderSceneVS(), NULL};
technique tech0 {
    pass p0 { FogEnable = TRUE; FogDensity = arr2[0]; PointScale_A = ts2[0].fv_2;
              VertexShader = vs_arr2[0]; }
    pass p1 { VertexShader = vs_arr2[1]; }
})");
  ASSERT_TRUE(binary && source);
  // Parameters as D3DX reports them: ts2[1].fv_2 = 4 (Wine's test reads the same default).
  float fv = 0;
  ASSERT_TRUE(binary->get_float(binary->parameter_by_name(rt::kNoHandle, "ts2[1].fv_2"), fv).ok);
  EXPECT_EQ(fv, 4.0f);
  for (rt::Effect* e : {source.get(), binary.get()}) {
    float one = 1.0f;
    ASSERT_TRUE(e->set_float_array(e->parameter_by_name(rt::kNoHandle, "arr2"), &one, 1).ok);
  }
  // The quad through arr2[0] * position, then pass 1's pre-transformed quad; fixed-function colour.
  rt::Image want = render(*source, 8, 8), got = render(*binary, 8, 8);
  EXPECT_EQ(fx9_test::compare_images(got, want, 1e-6f, 0.0f, "binary_wine_" + fx9_test::device_name({GetParam(), 0})), "");
}

INSTANTIATE_TEST_SUITE_P(Devices, Binary, ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
