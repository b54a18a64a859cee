// effects/bayer.fx against a CPU reference of the same formulas: a real colour picture (the Aloe
// view, reduced) mosaiced on the CPU into each Bayer pattern, uploaded as 8- and 16-bit samples
// (L8, L16: the bytes as a camera delivers them) and demosaiced on the GPU, bilinear and
// Malvar-He-Cutler, colour and grey. Borders mirror without repeating the edge in both.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fixtures.h"
#include "render_fixture.h"

namespace {

enum Pattern { RGGB, BGGR, GRBG, GBRG };
constexpr const char* kPatternNames[] = {"RGGB", "BGGR", "GRBG", "GBRG"};

// The colour (0 R, 1 G, 2 B) of pixel (x, y) in `pattern`.
uint32_t colour_at(Pattern pattern, uint32_t x, uint32_t y) {
  uint32_t ox = pattern == BGGR || pattern == GRBG, oy = pattern == BGGR || pattern == GBRG;
  uint32_t px = (x + ox) & 1, py = (y + oy) & 1;
  return px == py ? (px == 0 ? 0 : 2) : 1;
}

// What a camera would send: one sample per pixel, the colour the pattern puts there.
template <typename Sample>
std::vector<Sample> mosaic(const rt::Image& rgb, Pattern pattern) {
  const float full = float(std::numeric_limits<Sample>::max());
  std::vector<Sample> out(size_t(rgb.width) * rgb.height);
  for (uint32_t y = 0; y < rgb.height; ++y)
    for (uint32_t x = 0; x < rgb.width; ++x) {
      float v = std::clamp(rgb.at(x, y, colour_at(pattern, x, y)), 0.0f, 1.0f);
      out[size_t(y) * rgb.width + x] = Sample(std::lround(v * full));
    }
  return out;
}

// The samples as the GPU reads them from an L8 / L16 texture: 0..1.
template <typename Sample>
rt::Image as_floats(const std::vector<Sample>& raw, uint32_t w, uint32_t h) {
  rt::Image out(w, h, 1);
  const float full = float(std::numeric_limits<Sample>::max());
  for (size_t i = 0; i < raw.size(); ++i) out.data[i] = float(raw[i]) / full;
  return out;
}

// Mirrors without repeating the edge: -1 -> 1, n -> n - 2 (keeps each sample's colour).
int mirror(int i, int n) {
  i = std::abs(i);
  return (n - 1) - std::abs((n - 1) - i);
}

// The CPU reference of bayer.fx: the same sums in the same order.
rt::Image demosaic(const rt::Image& raw, Pattern pattern, bool malvar, bool grey) {
  rt::Image out(raw.width, raw.height, 4);
  const int w = int(raw.width), h = int(raw.height);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto at = [&](int dx, int dy) {
        return raw.at(uint32_t(mirror(x + dx, w)), uint32_t(mirror(y + dy, h)), 0);
      };
      uint32_t ox = pattern == BGGR || pattern == GRBG, oy = pattern == BGGR || pattern == GBRG;
      uint32_t px = (uint32_t(x) + ox) & 1, py = (uint32_t(y) + oy) & 1;
      float c = at(0, 0), rgb[3];
      float same_row_colour, same_column_colour, green, opposite;
      if (!malvar) {
        float horizontal = (at(-1, 0) + at(1, 0)) * 0.5f;
        float vertical = (at(0, -1) + at(0, 1)) * 0.5f;
        green = (horizontal + vertical) * 0.5f;
        opposite = (at(-1, -1) + at(1, -1) + at(-1, 1) + at(1, 1)) * 0.25f;
        same_row_colour = horizontal;
        same_column_colour = vertical;
      } else {
        float axis1h = at(-1, 0) + at(1, 0), axis1v = at(0, -1) + at(0, 1);
        float axis2h = at(-2, 0) + at(2, 0), axis2v = at(0, -2) + at(0, 2);
        float diagonal = at(-1, -1) + at(1, -1) + at(-1, 1) + at(1, 1);
        green = (4 * c + 2 * (axis1h + axis1v) - (axis2h + axis2v)) * 0.125f;
        opposite = (6 * c + 2 * diagonal - 1.5f * (axis2h + axis2v)) * 0.125f;
        same_row_colour = (5 * c + 4 * axis1h - axis2h - diagonal + 0.5f * axis2v) * 0.125f;
        same_column_colour = (5 * c + 4 * axis1v - axis2v - diagonal + 0.5f * axis2h) * 0.125f;
      }
      if (px == py) {
        // red (0, 0) or blue (1, 1)
        rgb[0] = px == 0 ? c : opposite;
        rgb[1] = green;
        rgb[2] = px == 0 ? opposite : c;
      } else {
        // green on a red row (py 0): red along the row; on a blue row, blue along the row
        rgb[0] = py == 0 ? same_row_colour : same_column_colour;
        rgb[1] = c;
        rgb[2] = py == 0 ? same_column_colour : same_row_colour;
      }
      if (malvar)
        for (float& v : rgb) v = std::clamp(v, 0.0f, 1.0f);
      float l = 0.299f * rgb[0] + 0.587f * rgb[1] + 0.114f * rgb[2];
      for (uint32_t k = 0; k < 3; ++k) out.at(uint32_t(x), uint32_t(y), k) = grey ? l : rgb[k];
      out.at(uint32_t(x), uint32_t(y), 3) = 1;
    }
  return out;
}

// The real Aloe view (data/aloeL.jpg), box-filtered down by 8 to 160x138: small renders, and
// detail up to the sampling limit, where demosaicing errs most.
rt::Image aloe_small() {
  rt::Image full;
  EXPECT_EQ(rt::read_image(fx9_test::source_path("data/aloeL.jpg"), full), "");
  const uint32_t f = 8;
  rt::Image out(full.width / f, full.height / f, 3);
  for (uint32_t y = 0; y < out.height; ++y)
    for (uint32_t x = 0; x < out.width; ++x)
      for (uint32_t c = 0; c < 3; ++c) {
        float s = 0;
        for (uint32_t j = 0; j < f; ++j)
          for (uint32_t i = 0; i < f; ++i) s += full.at(x * f + i, y * f + j, c);
        out.at(x, y, c) = s / float(f * f);
      }
  return out;
}

// PSNR of the RGB channels, ignoring a 2-pixel frame (where both methods only mirror).
double psnr(const rt::Image& got, const rt::Image& truth) {
  double se = 0;
  size_t n = 0;
  for (uint32_t y = 2; y + 2 < truth.height; ++y)
    for (uint32_t x = 2; x + 2 < truth.width; ++x)
      for (uint32_t c = 0; c < 3; ++c) {
        double d = double(got.at(x, y, c)) - double(truth.at(x, y, c));
        se += d * d;
        ++n;
      }
  return 10.0 * std::log10(1.0 / (se / double(n)));
}

class Bayer : public fx9_test::RenderTest {
 public:
  void SetUp() override {
    fx9_test::RenderTest::SetUp();
    if (HasFatalFailure()) return;
    std::string errors;
    fx::CompileOptions options;
    options.preprocess.include_dirs = {fx9_test::source_path("effects")};
    effect_ = rt::Effect::create_from_file(*renderer_, fx9_test::source_path("effects/bayer.fx"),
                                           options, errors);
    ASSERT_TRUE(effect_) << errors;
  }
  // Uploads the samples as they are (L8 for uint8_t, L16 for uint16_t) and runs `technique`.
  template <typename Sample>
  rt::Image run(const std::vector<Sample>& raw, uint32_t w, uint32_t h, Pattern pattern,
                const std::string& technique) {
    rt::Format f = sizeof(Sample) == 1 ? rt::Format::L8 : rt::Format::L16;
    textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D, f, w, h));
    EXPECT_EQ(textures_.back()->upload_raw(raw.data(), raw.size() * sizeof(Sample)), "");
    rt::Effect& e = *effect_;
    EXPECT_TRUE(
        e.set_texture(e.parameter_by_name(rt::kNoHandle, "inputImage"), textures_.back().get()).ok);
    float size[2] = {float(w), float(h)};
    EXPECT_TRUE(e.set_float_array(e.parameter_by_name(rt::kNoHandle, "imageSize"), size, 2).ok);
    EXPECT_TRUE(e.set_int(e.parameter_by_name(rt::kNoHandle, "bayerPattern"), int(pattern)).ok);
    return render(e, w, h, rt::Format::A32B32G32R32F, technique);
  }

  std::unique_ptr<rt::Effect> effect_;
};

// Every pattern, both methods, both outputs, 8 and 16 bits, on the whole picture borders
// included. The GPU and the CPU add the same float terms in the same order; 2e-6 leaves room for
// a driver's fused multiply-adds (each rounding at most 2^-24 of a sum below 16, /8).
template <typename Sample>
void expect_matches_reference(Bayer& t, const rt::Image& picture, const char* depth) {
  for (Pattern p : {RGGB, BGGR, GRBG, GBRG}) {
    std::vector<Sample> raw = mosaic<Sample>(picture, p);
    rt::Image samples = as_floats(raw, picture.width, picture.height);
    for (bool malvar : {false, true})
      for (bool grey : {false, true}) {
        std::string technique =
            std::string("aLive_Bayer") + (malvar ? "Malvar" : "Bilinear") + (grey ? "Grey" : "");
        rt::Image got = t.run(raw, picture.width, picture.height, p, technique);
        std::string name = std::string("bayer_") + kPatternNames[p] + "_" + depth + "_" + technique;
        EXPECT_EQ(fx9_test::compare_images(got, demosaic(samples, p, malvar, grey), 2e-6f, 0, name),
                  "")
            << name;
      }
  }
}

TEST_P(Bayer, EveryPatternMatchesTheCpuReferenceFrom8BitSamples) {
  expect_matches_reference<uint8_t>(*this, aloe_small(), "8bit");
}

TEST_P(Bayer, EveryPatternMatchesTheCpuReferenceFrom16BitSamples) {
  expect_matches_reference<uint16_t>(*this, aloe_small(), "16bit");
}

// The smallest frame the 5x5 kernels take (3x3: every mirrored tap lands inside), odd sizes.
TEST_P(Bayer, TinyOddFramesMirrorTheSameWay) {
  rt::Image picture = aloe_small();
  for (uint32_t side : {3u, 5u}) {
    rt::Image crop(side, side + 2, 3);
    for (uint32_t y = 0; y < crop.height; ++y)
      for (uint32_t x = 0; x < crop.width; ++x)
        for (uint32_t c = 0; c < 3; ++c) crop.at(x, y, c) = picture.at(x + 70, y + 60, c);
    for (Pattern p : {RGGB, GBRG}) {
      std::vector<uint8_t> raw = mosaic<uint8_t>(crop, p);
      rt::Image samples = as_floats(raw, crop.width, crop.height);
      EXPECT_EQ(fx9_test::compare_images(run(raw, crop.width, crop.height, p, "aLive_BayerMalvar"),
                                         demosaic(samples, p, true, false), 2e-6f, 0,
                                         "bayer_tiny_" + std::to_string(side)),
                "");
    }
  }
}

// The round trip: the mosaiced picture demosaiced against the picture itself. Malvar, He and
// Cutler report about 5.5 dB over bilinear on the Kodak set; this reduced view has detail up to
// the sampling limit, where every linear method aliases, and measures 27.5-27.6 dB bilinear and
// 29.6-29.7 dB MHC for each pattern (OSMesa and EGL alike): the bounds keep 1 dB and 0.6 dB.
TEST_P(Bayer, MosaicedPictureRoundTripsWithinEachMethodsKnownError) {
  rt::Image picture = aloe_small();
  for (Pattern p : {RGGB, BGGR, GRBG, GBRG}) {
    std::vector<uint16_t> raw = mosaic<uint16_t>(picture, p);
    double bilinear =
        psnr(run(raw, picture.width, picture.height, p, "aLive_BayerBilinear"), picture);
    double malvar = psnr(run(raw, picture.width, picture.height, p, "aLive_BayerMalvar"), picture);
    std::printf("%s: bilinear %.2f dB, Malvar-He-Cutler %.2f dB\n", kPatternNames[p], bilinear,
                malvar);
    EXPECT_GT(bilinear, 26.5) << kPatternNames[p];
    EXPECT_GT(malvar, bilinear + 1.5) << kPatternNames[p];
  }
}

TEST_P(Bayer, RawUploadChecksTheFormatAndTheSize) {
  rt::Texture l8(*device_, rt::TextureType::Tex2D, rt::Format::L8, 4, 2);
  std::vector<uint8_t> bytes(7);
  EXPECT_NE(l8.upload_raw(bytes.data(), bytes.size()).find("8 expected"), std::string::npos);
  rt::Texture rgba(*device_, rt::TextureType::Tex2D, rt::Format::A8R8G8B8, 4, 2);
  EXPECT_NE(rgba.upload_raw(bytes.data(), 8).find("L8 or L16"), std::string::npos);
  // L16 reads a 16-bit sample as sample / 65535, as D3DFMT_L16 does.
  rt::Texture l16(*device_, rt::TextureType::Tex2D, rt::Format::L16, 2, 1);
  std::vector<uint16_t> words = {0, 65535};
  ASSERT_EQ(l16.upload_raw(words.data(), 4), "");
  rt::Image back = l16.download();
  EXPECT_EQ(back.data[0], 0.0f);
  EXPECT_EQ(back.data[1], 1.0f);
}

INSTANTIATE_TEST_SUITE_P(Devices, Bayer,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
