// What real-world effect constructs render to: D3D10 texture objects against their tex2D twins,
// samplers bound by register through the device's SetTexture, device shader constants
// (SetPixelShaderConstantF) reaching register(cN) parameters, NULL pixel shaders, and matrix
// and array varyings carried across the interface. References are exact values the inputs
// determine; tolerances are float round-off unless a comment says otherwise.
#include <cmath>

#include "render_fixture.h"

namespace {

using fx9_test::RenderTest;

class Compat : public RenderTest {
 protected:
  // A 4x4 RGBA float texture whose texels are all distinct.
  rt::Texture& texture_4x4() {
    rt::Image img(4, 4, 4);
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) {
        img.at(x, y, 0) = float(x) / 3.0f;
        img.at(x, y, 1) = float(y) / 3.0f;
        img.at(x, y, 2) = float((x * 5 + y * 3) % 7) / 6.0f;
        img.at(x, y, 3) = 1.0f;
      }
    textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                                      rt::Format::A32B32G32R32F, 4, 4));
    EXPECT_EQ(textures_.back()->upload(img), "");
    source_ = img;
    return *textures_.back();
  }
  rt::Image source_;
};

const char* kQuadVS = R"(
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }
)";

TEST_P(Compat, Texture2DSampleRendersLikeItsTex2DTwin) {
  rt::Texture& tex = texture_4x4();
  const std::string states = "MinFilter = LINEAR; MagFilter = LINEAR; AddressU = CLAMP; AddressV = CLAMP;";
  auto d3d9 = effect(std::string(kQuadVS) + "texture t; sampler s = sampler_state { Texture = <t>; " +
                     states + R"( };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv * 1.3 - 0.1); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  auto d3d10 = effect(std::string(kQuadVS) + R"(Texture2D t;
SamplerState s { Filter = MIN_MAG_MIP_LINEAR; AddressU = Clamp; AddressV = Clamp; };
float4 PS(float2 uv : TEXCOORD0) : SV_Target { return t.Sample(s, uv * 1.3 - 0.1); }
technique T { pass P { VertexShader = compile vs_4_0_level_9_3 VS(); PixelShader = compile ps_4_0_level_9_3 PS(); } })");
  // The objects passed to a helper function and, as uniform compile arguments, to the entry.
  auto params = effect(std::string(kQuadVS) + R"(Texture2D t;
SamplerState s { Filter = MIN_MAG_MIP_LINEAR; AddressU = Clamp; AddressV = Clamp; };
float4 fetch(Texture2D tex, float2 uv, SamplerState smp) { return tex.Sample(smp, uv); }
float4 PS(float2 uv : TEXCOORD0, uniform Texture2D map, uniform SamplerState how) : SV_Target {
  return fetch(map, uv * 1.3 - 0.1, how);
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(t, s); } })");
  ASSERT_TRUE(d3d9 && d3d10 && params);
  for (rt::Effect* e : {d3d9.get(), d3d10.get(), params.get()})
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "t"), &tex).ok);
  rt::Image a = render(*d3d9, 12, 12), b = render(*d3d10, 12, 12), c = render(*params, 12, 12);
  // Same GL sampling path, so bit-identical.
  const std::string device = fx9_test::device_name({GetParam(), 0});
  EXPECT_EQ(fx9_test::compare_images(b, a, 0.0f, 0.0f, "compat_texture2d_sample_" + device), "");
  EXPECT_EQ(fx9_test::compare_images(c, a, 0.0f, 0.0f, "compat_texture2d_params_" + device), "");
}

TEST_P(Compat, LoadReadsTexelsAndGetDimensionsTheBoundSize) {
  rt::Texture& tex = texture_4x4();
  auto e = effect(std::string(kQuadVS) + R"(Texture2D t;
float4 PS(float2 uv : TEXCOORD0, float2 pixel : VPOS) : SV_Target {
  uint w, h;
  t.GetDimensions(w, h);
  float4 texel = t.Load(int3(pixel, 0));
  return float4(texel.rg, w / 10.0, h / 100.0);
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "t"), &tex).ok);
  rt::Image got = render(*e, 6, 6);
  for (uint32_t y = 0; y < 6; ++y)
    for (uint32_t x = 0; x < 6; ++x) {
      bool inside = x < 4 && y < 4;  // Load outside the texture reads zero
      EXPECT_NEAR(got.at(x, y, 0), inside ? source_.at(x, y, 0) : 0.0f, 1e-6) << x << "," << y;
      EXPECT_NEAR(got.at(x, y, 1), inside ? source_.at(x, y, 1) : 0.0f, 1e-6) << x << "," << y;
      EXPECT_NEAR(got.at(x, y, 2), 0.4f, 1e-6);
      EXPECT_NEAR(got.at(x, y, 3), 0.04f, 1e-6);
    }
}

TEST_P(Compat, SampleCmpComparesWithTheSamplersFunction) {
  rt::Texture& tex = texture_4x4();  // red channel x / 3
  auto e = effect(std::string(kQuadVS) + R"(Texture2D depth;
SamplerComparisonState shadow { Filter = COMPARISON_MIN_MAG_MIP_POINT; ComparisonFunc = LESS_EQUAL; };
float4 PS(float2 uv : TEXCOORD0) : SV_Target { return depth.SampleCmpLevelZero(shadow, uv, 0.5); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "depth"), &tex).ok);
  rt::Image got = render(*e, 4, 4);
  for (uint32_t x = 0; x < 4; ++x)  // 0.5 <= x / 3 passes for x = 2, 3
    EXPECT_EQ(got.at(x, 1, 0), x >= 2 ? 1.0f : 0.0f) << x;
}

// noise(), which glslang lacks, is fx9's gradient noise: within [-1, 1], 0 at every lattice point
// (as Perlin noise is), smooth between them (neighbouring samples 1/32 apart differ little), and
// not flat. The float, float2, float3 and float4 overloads all compile and agree on the x axis.
TEST_P(Compat, NoiseIsGradientNoise) {
  auto e = effect(R"(
float4 PS(float2 uv : TEXCOORD0) : COLOR {
  float2 p = floor(uv * 32.0) / 4.0;  // 8 lattice cells across, 4 samples a cell
  return float4(noise(p), noise(float3(p, 0)), noise(p.x) - noise(float4(p.x, 0, 0, 0)), 1);
}
technique T { pass P { PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Image got = render(*e, 32, 32);
  float lo = 0, hi = 0;
  for (uint32_t y = 0; y < 32; ++y)
    for (uint32_t x = 0; x < 32; ++x) {
      float n = got.at(x, y, 0);
      ASSERT_GE(n, -1.0f);
      ASSERT_LE(n, 1.0f);
      EXPECT_NEAR(n, got.at(x, y, 1), 1e-6f) << x << "," << y;  // float2 = float3 with z 0
      if (y == 0) {
        EXPECT_NEAR(got.at(x, y, 2), 0.0f, 1e-6f) << x;
      }
      if (x % 4 == 0 && y % 4 == 0) {
        EXPECT_NEAR(n, 0.0f, 1e-5f) << x << "," << y;
      }
      if (x > 0) {
        EXPECT_LT(std::fabs(n - got.at(x - 1, y, 0)), 0.6f) << x << "," << y;
      }
      lo = std::min(lo, n), hi = std::max(hi, n);
    }
  EXPECT_GT(hi - lo, 0.3f);
}

// lit() by HLSL's definition: (1, max(n.l, 0), n.l < 0 || n.h < 0 ? 0 : pow(n.h, m), 1).
// (glslang's own lit multiplies n.h by m: a Blinn-Phong material came out white.)
TEST_P(Compat, LitRaisesTheHalfVectorTermToThePower) {
  auto e = effect(R"(
float4 PS(float2 uv : TEXCOORD0) : COLOR { return lit(uv.y * 2 - 1, uv.x, 8.0); }
technique T { pass P { PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Image got = render(*e, 4, 4);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      float n_dot_l = (y + 0.5f) / 4 * 2 - 1, n_dot_h = (x + 0.5f) / 4;
      EXPECT_NEAR(got.at(x, y, 0), 1.0f, 1e-6f);
      EXPECT_NEAR(got.at(x, y, 1), std::max(n_dot_l, 0.0f), 1e-6f);
      EXPECT_NEAR(got.at(x, y, 2), n_dot_l < 0 ? 0.0f : std::pow(n_dot_h, 8.0f), 1e-5f)
          << x << "," << y;
      EXPECT_NEAR(got.at(x, y, 3), 1.0f, 1e-6f);
    }
}

TEST_P(Compat, StaticInitializersReadMatrixSwizzles) {
  // MikuMikuEffect's `static float3 AcsOffset = WorldMatrix._41_42_43;`: glslang stores the
  // swizzle's index instead of the elements unless fx9 spells the components out.
  auto e = effect(R"(
float4x4 W;
static float2 Offset = W._41_42;
static float Scale = length(W._11_12_13);
static float3 Rows[2] = { W._m00_m01_m02, W._21_22_23 };
float4 PS() : COLOR { return float4(Offset, Scale * 0.1, Rows[0].y + Rows[1].z); }
technique T { pass P { PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  // D3DX order, m[(r - 1) * 4 + (c - 1)] = _rc.
  float m[16] = {0.3f, 0.02f, 0.4f, 0, 0, 0, 0.05f, 0, 0, 0, 0.7f, 0, 0.25f, 0.5f, 0, 1};
  ASSERT_TRUE(e->set_matrix(e->parameter_by_name(rt::kNoHandle, "W"), m).ok);
  rt::Image got = render(*e, 2, 2);
  EXPECT_NEAR(got.at(0, 0, 0), 0.25f, 1e-6f);  // _41
  EXPECT_NEAR(got.at(0, 0, 1), 0.5f, 1e-6f);   // _42
  EXPECT_NEAR(got.at(0, 0, 2), std::sqrt(0.3f * 0.3f + 0.02f * 0.02f + 0.4f * 0.4f) * 0.1f, 1e-6f);
  EXPECT_NEAR(got.at(0, 0, 3), 0.02f + 0.05f, 1e-6f);  // _12 + _23
}

TEST_P(Compat, SamplerArrayElementsHaveTheirOwnTexturesAndStates) {
  // sampler s[2] = { sampler_state { ... }, sampler_state { ... } }: element k is its own D3D9
  // sampler, with its texture and states (here 1 x 1 textures of two colours, and a border
  // colour on the second that CLAMP ignores but BORDER reads).
  auto e = effect(R"(
texture TexA; texture TexB;
sampler Samps[2] = {
  sampler_state { Texture = <TexA>; MinFilter = POINT; MagFilter = POINT; AddressU = CLAMP; AddressV = CLAMP; },
  sampler_state { Texture = <TexB>; MinFilter = POINT; MagFilter = POINT; AddressU = BORDER; AddressV = BORDER;
                  BorderColor = 0x00ff0000; } };
float4 PS(float2 uv : TEXCOORD0) : COLOR {
  return tex2D(Samps[0], uv) * 0.5 + tex2D(Samps[1], uv + float2(2, 0)) * 0.25;
}
technique T { pass P { PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  auto solid = [&](float r, float g, float b) {
    rt::Image img(1, 1, 4);
    img.data = {r, g, b, 1};
    textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                                      rt::Format::A32B32G32R32F, 1, 1));
    EXPECT_EQ(textures_.back()->upload(img), "");
    return textures_.back().get();
  };
  ASSERT_TRUE(
      e->set_texture(e->parameter_by_name(rt::kNoHandle, "TexA"), solid(0.2f, 0.4f, 0.6f)).ok);
  ASSERT_TRUE(
      e->set_texture(e->parameter_by_name(rt::kNoHandle, "TexB"), solid(0.8f, 0.8f, 0.8f)).ok);
  rt::Image got = render(*e, 2, 2);
  // Samps[1] reads outside [0, 1] under BORDER: its border colour, red (0x00ff0000, alpha 0).
  EXPECT_NEAR(got.at(0, 0, 0), 0.1f + 0.25f, 1e-6f);
  EXPECT_NEAR(got.at(0, 0, 1), 0.2f, 1e-6f);
  EXPECT_NEAR(got.at(0, 0, 2), 0.3f, 1e-6f);
  EXPECT_NEAR(got.at(0, 0, 3), 0.5f, 1e-6f);
}

TEST_P(Compat, RegisterSamplerReadsTheDevicesTextureStage) {
  rt::Texture& tex = texture_4x4();
  auto e = effect(R"(sampler TextureSampler : register(s1);
float4 main(float4 color : COLOR0, float2 uv : TEXCOORD0) : COLOR0 { return tex2D(TextureSampler, uv) * color; }
technique T { pass P { PixelShader = compile ps_2_0 main(); } })");
  ASSERT_TRUE(e);
  EXPECT_NE(renderer_->set_texture(16, &tex), "");
  ASSERT_EQ(renderer_->set_texture(1, &tex), "");
  rt::Image got = render(*e, 4, 4);
  // Point sampling at texel centres; the quad's missing diffuse is D3D9's opaque white.
  EXPECT_EQ(fx9_test::compare_images(got, source_, 1e-6f, 0.0f,
                                     "compat_register_sampler_" + fx9_test::device_name({GetParam(), 0})),
            "");
}

TEST_P(Compat, DeviceShaderConstantsReachRegisterParameters) {
  auto e = effect(std::string(kQuadVS) + R"(float4 Tint : register(c4) = {0.1, 0.2, 0.3, 0.4};
float4x4 M : register(c8);
float4 PS(float2 uv : TEXCOORD0) : COLOR { return Tint + mul(float4(1, 0, 0, 0), M); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  // Registers c8..c11 hold M's columns (HLSL's default column_major): row 0 of M is
  // (c8.x, c9.x, c10.x, c11.x).
  float columns[16] = {0.01f, 0, 0, 0, 0.02f, 0, 0, 0, 0.03f, 0, 0, 0, 0.04f, 0, 0, 0};
  ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 8, columns, 4), "");
  EXPECT_NE(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 255, columns, 2), "");
  // The effect's Begin/BeginPass commits its own values first; a device call inside the pass
  // then wins, as in D3D9.
  textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                                    rt::Format::A32B32G32R32F, 2, 2));
  ASSERT_EQ(renderer_->set_render_target(0, textures_.back().get()), "");
  uint32_t passes = 0;
  ASSERT_TRUE(e->begin(&passes).ok);
  ASSERT_TRUE(e->begin_pass(0).ok);
  float tint[4] = {0.5f, 0.25f, 0.125f, 1.0f};
  ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 4, tint, 1), "");
  ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 8, columns, 4), "");
  ASSERT_TRUE(e->draw_quad().ok);
  ASSERT_TRUE(e->end_pass().ok);
  ASSERT_TRUE(e->end().ok);
  rt::Image got = renderer_->read_target(0);
  const float want[4] = {0.51f, 0.27f, 0.155f, 1.04f};
  for (uint32_t c = 0; c < 4; ++c) EXPECT_NEAR(got.at(1, 1, c), want[c], 1e-6) << c;
  // A vertex-stage constant does not reach the pixel stage.
  ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Vertex, 4, columns, 1), "");
  rt::Image again = render(*e, 2, 2);
  EXPECT_NEAR(again.at(0, 0, 0), 0.1f, 1e-6);  // the effect's own Tint, committed at BeginPass
}

TEST_P(Compat, PassStateShaderConstantsWriteTheDeviceRegisters) {
  // VertexShaderConstant4[8] = <World> and friends: the pass writes the registers, after the
  // effect's own commit, so the register(cN) parameters read the named parameters' values. A
  // matrix fills a register per column (column_major), as the shader reads it.
  auto e = effect(std::string(kQuadVS) + R"(float4 Tint : register(c4) = {0.1, 0.2, 0.3, 0.4};
float4x4 M : register(c8);
float4 Other = {0.5, 0.25, 0.125, 1};
float4x4 World;
bool Flags[2] = {true, false};
float4 PS(float2 uv : TEXCOORD0) : COLOR { return Tint + mul(float4(1, 0, 0, 0), M); }
technique T { pass P {
  PixelShaderConstant1[4] = <Other>; PixelShaderConstant4[8] = <World>;
  VertexShaderConstantF[0] = float4(1, 2, 3, 4); VertexShaderConstantB[2] = <Flags>;
  VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  float world[16] = {0.01f, 0.02f, 0.03f, 0.04f, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  ASSERT_TRUE(e->set_matrix(e->parameter_by_name(rt::kNoHandle, "World"), world).ok);
  rt::Image got = render(*e, 2, 2);
  const float want[4] = {0.51f, 0.27f, 0.155f, 1.04f};
  for (uint32_t c = 0; c < 4; ++c) EXPECT_NEAR(got.at(1, 1, c), want[c], 1e-6) << c;
  const rt::ShaderConstants& vs = renderer_->constants(rt::ShaderStage::Vertex);
  EXPECT_EQ(vs.f[0][3], 4.0f);
  EXPECT_TRUE(vs.b[2]);
  EXPECT_FALSE(vs.b[3]);
}

TEST_P(Compat, NullPixelShaderOutputsTheDiffuseColour) {
  auto e = effect(R"(
void VS(float4 p : POSITION, out float4 op : POSITION, out float4 c : COLOR0) { op = p; c = float4(0.25, 0.5, 0.75, 1); }
float4 VSPlain(float4 p : POSITION) : POSITION { return p; }
technique Diffuse { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = NULL; } }
technique White { pass P { VertexShader = compile vs_2_0 VSPlain(); PixelShader = 0; } })");
  ASSERT_TRUE(e);
  rt::Image diffuse = render(*e, 2, 2, rt::Format::A32B32G32R32F, "Diffuse");
  rt::Image white = render(*e, 2, 2, rt::Format::A32B32G32R32F, "White");
  const float want[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  for (uint32_t c = 0; c < 4; ++c) {
    EXPECT_FLOAT_EQ(diffuse.at(1, 1, c), want[c]);
    EXPECT_FLOAT_EQ(white.at(1, 1, c), 1.0f);
  }
}

TEST_P(Compat, MatrixAndArrayVaryingsArriveIntact) {
  auto e = effect(R"(
struct VSOut { float4 pos : POSITION; float3x3 basis : TEXCOORD1; float2 taps[2] : TEXCOORD4; };
VSOut VS(float4 p : POSITION) {
  VSOut o; o.pos = p;
  o.basis = float3x3(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9);
  o.taps[0] = float2(0.01, 0.02); o.taps[1] = float2(0.03, 0.04);
  return o;
}
float4 PS(VSOut i) : COLOR { return float4(i.basis[0][1], i.basis[2][0], i.basis[1][2], i.taps[1].y + i.taps[0].x); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Image got = render(*e, 2, 2);
  const float want[4] = {0.2f, 0.7f, 0.6f, 0.05f};
  for (uint32_t c = 0; c < 4; ++c) EXPECT_NEAR(got.at(0, 0, c), want[c], 1e-6) << c;
}

INSTANTIATE_TEST_SUITE_P(Devices, Compat,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
