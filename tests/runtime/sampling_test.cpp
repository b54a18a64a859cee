// Sampler states against a float CPU reference of D3D9's sampling rules: every address mode
// with POINT and LINEAR filtering, BORDER with a D3DCOLOR, MipFilter NONE/POINT/LINEAR (between
// levels too) and
// MaxMipLevel.
#include <cmath>

#include "render_fixture.h"

namespace {

using fx9_test::RenderTest;

// D3DTEXTUREADDRESS applied to an integer texel index; -1 means "border".
int address(int i, int n, const std::string& mode) {
  if (mode == "WRAP") return ((i % n) + n) % n;
  if (mode == "MIRROR") {
    int p = ((i % (2 * n)) + 2 * n) % (2 * n);
    return p < n ? p : 2 * n - 1 - p;
  }
  if (mode == "CLAMP") return std::clamp(i, 0, n - 1);
  if (mode == "BORDER") return (i < 0 || i >= n) ? -1 : i;
  // MIRRORONCE: mirror about 0 once, then clamp.
  int m = i < 0 ? -i - 1 : i;
  return std::min(m, n - 1);
}

struct Source {
  rt::Image image;
  std::array<float, 4> border;
  std::array<float, 4> texel(int x, int y, const std::string& mode) const {
    int ax = address(x, int(image.width), mode), ay = address(y, int(image.height), mode);
    if (ax < 0 || ay < 0) return border;
    return {image.at(uint32_t(ax), uint32_t(ay), 0), image.at(uint32_t(ax), uint32_t(ay), 1),
            image.at(uint32_t(ax), uint32_t(ay), 2), image.at(uint32_t(ax), uint32_t(ay), 3)};
  }
  // D3D9 (and GL): texel centres at (i + 0.5) / n.
  std::array<float, 4> sample(float u, float v, const std::string& mode, bool linear) const {
    float x = u * float(image.width), y = v * float(image.height);
    if (!linear) return texel(int(std::floor(x)), int(std::floor(y)), mode);
    x -= 0.5f;
    y -= 0.5f;
    int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    float fx = x - float(x0), fy = y - float(y0);
    std::array<float, 4> out{};
    auto a = texel(x0, y0, mode), b = texel(x0 + 1, y0, mode), c = texel(x0, y0 + 1, mode),
         d = texel(x0 + 1, y0 + 1, mode);
    for (int k = 0; k < 4; ++k)
      out[size_t(k)] = (a[size_t(k)] * (1 - fx) + b[size_t(k)] * fx) * (1 - fy) +
                       (c[size_t(k)] * (1 - fx) + d[size_t(k)] * fx) * fy;
    return out;
  }
};

Source make_source() {
  Source s;
  s.image = rt::Image(4, 4, 4);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      s.image.at(x, y, 0) = float(x) / 3.0f;
      s.image.at(x, y, 1) = float(y) / 3.0f;
      s.image.at(x, y, 2) = float((x * 7 + y * 3) % 5) / 4.0f;
      s.image.at(x, y, 3) = 1.0f;
    }
  s.border = {1.0f, 0.0f, 0.0f, float(0x80) / 255.0f};  // 0x80ff0000
  return s;
}

class Sampling : public RenderTest {};

// uv spans -1..2 over the target so every address mode shows its pattern on both sides.
std::string sampling_effect(const std::string& mode, const std::string& filter) {
  return R"(
texture tex;
sampler s = sampler_state { Texture = <tex>; MinFilter = )" +
         filter + "; MagFilter = " + filter + "; MipFilter = NONE; AddressU = " + mode +
         "; AddressV = " + mode + R"(; BorderColor = 0x80ff0000; };
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv * 3 - 1; return o; }
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })";
}

TEST_P(Sampling, EveryAddressModeAndFilterMatchesTheReference) {
  Source src = make_source();
  rt::Texture tex(*device_, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, 4, 4);
  ASSERT_EQ(tex.upload(src.image), "");
  const uint32_t W = 24, H = 24;
  for (const char* mode : {"WRAP", "MIRROR", "CLAMP", "BORDER", "MIRRORONCE"}) {
    for (const char* filter : {"POINT", "LINEAR"}) {
      auto e = effect(sampling_effect(mode, filter));
      ASSERT_TRUE(e);
      ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "tex"), &tex).ok);
      rt::Image got = render(*e, W, H);
      rt::Image want(W, H, 4);
      for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
          // Interpolated uv at the pixel centre: ((x + 0.5) / W) * 3 - 1, as D3D9 has it.
          float u = (float(x) + 0.5f) / W * 3 - 1, v = (float(y) + 0.5f) / H * 3 - 1;
          auto c = src.sample(u, v, mode, std::string(filter) == "LINEAR");
          for (uint32_t k = 0; k < 4; ++k) want.at(x, y, k) = c[k];
        }
      // POINT: exact. LINEAR: llvmpipe quantises each bilinear weight to 8 bits (D3D9 hardware
      // to 6 or more), so a channel may be off by 1/256 of the texel step per axis; the largest
      // step here is 1.0 (across the wrap), hence 2/256 (plus float slack).
      float tolerance = std::string(filter) == "LINEAR" ? 2.05f / 256 : 1e-6f;
      std::string name = std::string("sampling_") + mode + "_" + filter + "_" +
                         fx9_test::device_name({GetParam(), 0});
      EXPECT_EQ(fx9_test::compare_images(got, want, tolerance, 0.0f, name), "")
          << mode << " " << filter;
    }
  }
}

TEST_P(Sampling, MipFiltersNonePointLinearAndMaxMipLevel) {
  // 8x8 texture, mips by box filter; a 4x4 target maps one pixel to 2x2 texels: LOD 1.
  rt::Image base(8, 8, 4);
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      float v = ((x + y) % 2) ? 1.0f : 0.0f;  // checkerboard: level 1 is uniform 0.5
      base.at(x, y, 0) = base.at(x, y, 1) = base.at(x, y, 2) = v;
      base.at(x, y, 3) = 1;
    }
  rt::Texture tex(*device_, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, 8, 8, 1, 0);
  ASSERT_EQ(tex.upload(base), "");
  tex.generate_mipmaps();
  auto run = [&](const std::string& mip, int max_level, uint32_t size) {
    auto e = effect(R"(
texture tex;
sampler s = sampler_state { Texture = <tex>; MinFilter = POINT; MagFilter = POINT; MipFilter = )" +
                    mip + "; MaxMipLevel = " + std::to_string(max_level) + R"(; };
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
    EXPECT_TRUE(e);
    EXPECT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "tex"), &tex).ok);
    return render(*e, size, size);
  };
  // NONE at LOD 1 still reads level 0: pixel (i, j) reads texel (2i + 1, 2j + 1), (i + j) even ->
  // 0.
  rt::Image none = run("NONE", 0, 4);
  EXPECT_FLOAT_EQ(none.at(0, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(none.at(1, 0, 0), 0.0f);
  // POINT at LOD 1 reads level 1: the checkerboard's box-filtered 0.5.
  rt::Image point = run("POINT", 0, 4);
  EXPECT_NEAR(point.at(0, 0, 0), 0.5f, 1e-6f);
  EXPECT_NEAR(point.at(3, 2, 0), 0.5f, 1e-6f);
  // MaxMipLevel 1 at LOD 0 (8x8 target): level 1 is the largest level used.
  rt::Image clamped = run("POINT", 1, 8);
  EXPECT_NEAR(clamped.at(5, 5, 0), 0.5f, 1e-6f);
  rt::Image unclamped = run("POINT", 0, 8);
  EXPECT_FLOAT_EQ(unclamped.at(0, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(unclamped.at(1, 0, 0), 1.0f);
  // MipFilter NONE ignores MaxMipLevel.
  rt::Image none_clamped = run("NONE", 1, 8);
  EXPECT_FLOAT_EQ(none_clamped.at(1, 0, 0), 1.0f);
  // LINEAR between levels: a 6x6 target reads the 8x8 texture at LOD log2(8/6) = 0.415, so
  // each pixel is (1 - 0.415) * (its level-0 texel) + 0.415 * 0.5. POINT at that LOD rounds to
  // level 0. llvmpipe computes the LOD with an 8-bit fraction: tolerance 1/64.
  const float lod = std::log2(8.0f / 6.0f);
  rt::Image linear = run("LINEAR", 0, 6);
  rt::Image nearest = run("POINT", 0, 6);
  for (uint32_t y = 0; y < 6; ++y)
    for (uint32_t x = 0; x < 6; ++x) {
      float level0 = nearest.at(x, y, 0);
      EXPECT_TRUE(level0 == 0.0f || level0 == 1.0f) << "POINT mip at LOD 0.415 reads level 0";
      EXPECT_NEAR(linear.at(x, y, 0), (1 - lod) * level0 + lod * 0.5f, 1.0f / 64) << x << "," << y;
    }
}

INSTANTIATE_TEST_SUITE_P(Devices, Sampling,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
