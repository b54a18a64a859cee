// D3D9's conventions, probed pixel by pixel against values computed by hand from D3D9's rules.
#include "render_fixture.h"

namespace {

using fx9_test::RenderTest;

const char* kPrelude = R"(
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }
)";

TEST_P(RenderTest, TopLeftPixelOfAn8x8TargetSamplesUv0_0625ThroughAD3D9Quad) {
  auto e = effect(std::string(kPrelude) + R"(
    float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Image img = render(*e, 8, 8);
  // Pixel (i, j) of a W x H target: uv = ((i + 0.5) / W, (j + 0.5) / H), exactly (1e-6): the
  // fill-rule bias of the position is taken back out of every varying.
  const float kExact = 1e-6f;
  EXPECT_NEAR(img.at(0, 0, 0), 0.0625f, kExact);
  EXPECT_NEAR(img.at(0, 0, 1), 0.0625f, kExact);
  EXPECT_NEAR(img.at(7, 0, 0), 0.9375f, kExact);
  EXPECT_NEAR(img.at(0, 7, 1), 0.9375f, kExact);  // memory row 7 is the bottom row
  EXPECT_NEAR(img.at(3, 5, 0), 0.4375f, kExact);
  EXPECT_NEAR(img.at(3, 5, 1), 0.6875f, kExact);
}

TEST_P(RenderTest, PassWithoutVertexShaderTakesPretransformedVertices) {
  auto e = effect(R"(
    float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }
    technique T { pass P { VertexShader = NULL; PixelShader = compile ps_2_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Image img = render(*e, 8, 4);
  const float kTie = 1e-6f;  // exact: the fill-rule bias is taken out of the varyings
  EXPECT_FLOAT_EQ(img.at(0, 0, 0), 0.0625f);
  EXPECT_NEAR(img.at(0, 0, 1), 0.125f, kTie);
  EXPECT_FLOAT_EQ(img.at(7, 3, 0), 0.9375f);
  EXPECT_NEAR(img.at(7, 3, 1), 0.875f, kTie);
}

TEST_P(RenderTest, ClipSpaceQuadKeepsD3D9sHalfTexelShift) {
  auto e = effect(std::string(kPrelude) + R"(
    float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Texture target(*device_, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, 8, 8);
  ASSERT_EQ(renderer_->set_render_target(0, &target), "");
  uint32_t passes;
  ASSERT_TRUE(e->begin(&passes).ok);
  ASSERT_TRUE(e->begin_pass(0).ok);
  ASSERT_TRUE(e->draw_clip_quad().ok);
  ASSERT_TRUE(e->end_pass().ok);
  ASSERT_TRUE(e->end().ok);
  rt::Image img = renderer_->read_target(0);
  // D3D9 puts pixel centres on integer coordinates: a -1..1 quad samples pixel i at u = i / W,
  // and covers every pixel (the top row lies on the quad's top edge: D3D9's top-left rule
  // includes it).
  const float kTie = 1e-6f;  // exact: the fill-rule bias is taken out of the varyings
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      EXPECT_FLOAT_EQ(img.at(x, y, 3), 1.0f) << x << "," << y << " not covered";
      EXPECT_NEAR(img.at(x, y, 0), x / 8.0f, 1e-6f);
      EXPECT_NEAR(img.at(x, y, 1), y / 8.0f, kTie);
    }
}

TEST_P(RenderTest, VposIsTheIntegerPixelAndRowZeroIsTheTop) {
  auto e = effect(std::string(kPrelude) + R"(
    float4 PS(float2 uv : TEXCOORD0, float2 pixel : VPOS) : COLOR { return float4(pixel, 0, 1); }
    technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Image img = render(*e, 5, 3);
  for (uint32_t y = 0; y < 3; ++y)
    for (uint32_t x = 0; x < 5; ++x) {
      EXPECT_FLOAT_EQ(img.at(x, y, 0), float(x));
      EXPECT_FLOAT_EQ(img.at(x, y, 1), float(y));
    }
}

TEST_P(RenderTest, ClipDepthRangeIsZeroToOne) {
  // D3D9 clips z outside [0, w]; GL's default would keep z = -0.5 (its range is [-w, w]).
  auto e = effect(R"(
float z;
float4 VS(float4 p : POSITION, uniform float depth) : POSITION { return float4(p.xy, depth, 1); }
float4 PS() : COLOR { return float4(1, 1, 1, 1); }
technique T { pass P { ZEnable = FALSE; VertexShader = compile vs_3_0 VS(z); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Handle z = e->parameter_by_name(rt::kNoHandle, "z");
  for (float depth : {-0.5f, 0.0f, 0.5f, 1.0f, 1.5f}) {
    ASSERT_TRUE(e->set_float(z, depth).ok);
    rt::Image img = render(*e, 2, 2);
    bool drawn = img.at(0, 0, 0) == 1.0f;
    EXPECT_EQ(drawn, depth >= 0.0f && depth <= 1.0f) << "z = " << depth;
  }
}

TEST_P(RenderTest, CubeTexturesSampleTheFaceD3D9Names) {
  auto e = effect(R"(
textureCUBE env;
samplerCUBE s = sampler_state { Texture = <env>; };
float3 dir;
float4 PS() : COLOR { return texCUBE(s, dir); }
technique T { pass P { PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Texture cube(*device_, rt::TextureType::Cube, rt::Format::A32B32G32R32F, 1, 1);
  // D3DCUBEMAP_FACE order +X, -X, +Y, -Y, +Z, -Z: face f holds the value f / 8.
  for (uint32_t f = 0; f < 6; ++f) {
    rt::Image face(1, 1, 4, float(f) / 8);
    ASSERT_EQ(cube.upload(face, 0, f), "");
  }
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "env"), &cube).ok);
  const std::array<float, 4> dirs[6] = {{1, 0, 0, 0},  {-1, 0, 0, 0}, {0, 1, 0, 0},
                                        {0, -1, 0, 0}, {0, 0, 1, 0},  {0, 0, -1, 0}};
  for (uint32_t f = 0; f < 6; ++f) {
    ASSERT_TRUE(e->set_vector(e->parameter_by_name(rt::kNoHandle, "dir"), dirs[f]).ok);
    EXPECT_FLOAT_EQ(render(*e, 1, 1).at(0, 0, 0), float(f) / 8) << "face " << f;
  }
}

TEST_P(RenderTest, VolumeTexturesSampleTheirSlices) {
  auto e = effect(R"(
texture3D vol;
sampler3D s = sampler_state { Texture = <vol>; MinFilter = POINT; MagFilter = POINT; };
float3 at;
float4 PS() : COLOR { return tex3D(s, at); }
technique T { pass P { PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  // 2x2x2, uploaded as its slices stacked vertically; texel (x, y, z) holds x + 2y + 4z.
  rt::Texture vol(*device_, rt::TextureType::Tex3D, rt::Format::R32F, 2, 2, 2);
  rt::Image slices(2, 4, 1);
  for (uint32_t z = 0; z < 2; ++z)
    for (uint32_t y = 0; y < 2; ++y)
      for (uint32_t x = 0; x < 2; ++x) slices.at(x, z * 2 + y, 0) = float(x + 2 * y + 4 * z);
  ASSERT_EQ(vol.upload(slices), "");
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "vol"), &vol).ok);
  for (uint32_t z = 0; z < 2; ++z)
    for (uint32_t y = 0; y < 2; ++y)
      for (uint32_t x = 0; x < 2; ++x) {
        std::array<float, 4> at = {0.25f + 0.5f * x, 0.25f + 0.5f * y, 0.25f + 0.5f * z, 0};
        ASSERT_TRUE(e->set_vector(e->parameter_by_name(rt::kNoHandle, "at"), at).ok);
        EXPECT_FLOAT_EQ(render(*e, 1, 1).at(0, 0, 0), float(x + 2 * y + 4 * z)) << x << y << z;
      }
}

INSTANTIATE_TEST_SUITE_P(Devices, RenderTest,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
