// The thesis's effects (effects/*.fx) on real images against float CPU references of the same
// algorithms: grey conversion, separable Gaussian, Prewitt products, Harris cornerness and
// distortion correction.
#include <cmath>

#include "fixtures.h"
#include "render_fixture.h"

namespace {

class Thesis : public fx9_test::RenderTest {
 protected:
  std::unique_ptr<rt::Effect> load(const std::string& file) {
    std::string errors;
    fx::CompileOptions options;
    options.preprocess.include_dirs = {fx9_test::source_path("effects")};
    auto e = rt::Effect::create_from_file(*renderer_, fx9_test::source_path("effects/" + file),
                                          options, errors);
    EXPECT_TRUE(e) << errors;
    return e;
  }
  // Uploads `img` as inputImage and runs `technique` into a float target of the same size.
  rt::Image apply(rt::Effect& e, const std::string& technique, const rt::Image& img) {
    textures_.push_back(std::make_unique<rt::Texture>(
        *device_, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, img.width, img.height));
    EXPECT_EQ(textures_.back()->upload(img.with_channels(4)), "");
    EXPECT_TRUE(
        e.set_texture(e.parameter_by_name(rt::kNoHandle, "inputImage"), textures_.back().get()).ok);
    float size[2] = {float(img.width), float(img.height)};
    EXPECT_TRUE(e.set_float_array(e.parameter_by_name(rt::kNoHandle, "imageSize"), size, 2).ok);
    float texel[2] = {1.0f / float(img.width), 1.0f / float(img.height)};
    EXPECT_TRUE(e.set_float_array(e.parameter_by_name(rt::kNoHandle, "texelSize"), texel, 2).ok);
    return render(e, img.width, img.height, rt::Format::A32B32G32R32F, technique);
  }
};

// The real Aloe image, box-filtered down by 8 to 160x138 to keep the tests fast.
rt::Image aloe_small() {
  rt::Image full;
  EXPECT_EQ(rt::read_image(fx9_test::source_path("data/aloeL.jpg"), full), "");
  uint32_t f = 8;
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

float clamped(const rt::Image& img, int x, int y, uint32_t c) {
  x = std::clamp(x, 0, int(img.width) - 1);
  y = std::clamp(y, 0, int(img.height) - 1);
  return img.at(uint32_t(x), uint32_t(y), c);
}

rt::Image grey_reference(const rt::Image& rgb) {
  rt::Image g(rgb.width, rgb.height, 4);
  for (uint32_t y = 0; y < rgb.height; ++y)
    for (uint32_t x = 0; x < rgb.width; ++x) {
      float l = 0.299f * rgb.at(x, y, 0) + 0.587f * rgb.at(x, y, 1) + 0.114f * rgb.at(x, y, 2);
      g.at(x, y, 0) = g.at(x, y, 1) = g.at(x, y, 2) = l;
      g.at(x, y, 3) = 1;
    }
  return g;
}

TEST_P(Thesis, GreyConversionMatchesEquation4_4) {
  auto e = load("grey.fx");
  ASSERT_TRUE(e);
  rt::Image src = aloe_small();
  rt::Image got = apply(*e, "aLive_GreyConversion", src);
  // Float texture, POINT sampling at texel centres: only float rounding differs.
  EXPECT_EQ(fx9_test::compare_images(got, grey_reference(src), 1e-5f, 0, "thesis_grey"), "");
}

TEST_P(Thesis, SeparableGaussianMatchesA5TapBinomialWithClampedBorders) {
  auto e = load("gaussian.fx");
  ASSERT_TRUE(e);
  rt::Image src = grey_reference(aloe_small());
  ASSERT_TRUE(e->set_float(e->parameter_by_name(rt::kNoHandle, "horConv_horTexelStride"),
                           1.0f / float(src.width))
                  .ok);
  ASSERT_TRUE(e->set_float(e->parameter_by_name(rt::kNoHandle, "verConv_verTexelStride"),
                           1.0f / float(src.height))
                  .ok);
  rt::Image horizontal = apply(*e, "aLive_HorizontalConvolution", src);
  rt::Image both = apply(*e, "aLive_VerticalConvolution", horizontal);
  const float w[5] = {1, 4, 6, 4, 1};
  rt::Image h(src.width, src.height, 4), v(src.width, src.height, 4);
  for (uint32_t y = 0; y < src.height; ++y)
    for (uint32_t x = 0; x < src.width; ++x)
      for (uint32_t c = 0; c < 4; ++c) {
        float s = 0;
        for (int k = -2; k <= 2; ++k) s += w[k + 2] * clamped(src, int(x) + k, int(y), c);
        h.at(x, y, c) = s / 16;
      }
  for (uint32_t y = 0; y < src.height; ++y)
    for (uint32_t x = 0; x < src.width; ++x)
      for (uint32_t c = 0; c < 4; ++c) {
        float s = 0;
        for (int k = -2; k <= 2; ++k) s += w[k + 2] * clamped(h, int(x), int(y) + k, c);
        v.at(x, y, c) = s / 16;
      }
  EXPECT_EQ(fx9_test::compare_images(horizontal, h, 1e-5f, 0, "thesis_gauss_h"), "");
  EXPECT_EQ(fx9_test::compare_images(both, v, 1e-5f, 0, "thesis_gauss_hv"), "");
  // Two taps per bilinear fetch: the same kernel but for the filtering weights' fixed point.
  // At 8 bits the pair's 0.2 offset is off by up to 1/512, which moves a weight of 5/16 by
  // 0.0006 of the neighbours' difference; 2e-3 allows 6-bit filtering (the D3D9 minimum).
  rt::Image paired = apply(*e, "aLive_VerticalConvolutionBilinear",
                           apply(*e, "aLive_HorizontalConvolutionBilinear", src));
  EXPECT_EQ(fx9_test::compare_images(paired, v, 2e-3f, 0, "thesis_gauss_bilinear"), "");
  float worst = 0;
  for (size_t i = 0; i < paired.data.size(); ++i) worst = std::max(worst, std::abs(paired.data[i] - v.data[i]));
  std::printf("bilinear-paired Gaussian vs exact: max %.2g\n", worst);
}

TEST_P(Thesis, PrewittProductsAndHarrisCornerness) {
  auto prewitt = load("prewitt.fx");
  auto harris = load("harris.fx");
  ASSERT_TRUE(prewitt && harris);
  rt::Image grey = grey_reference(aloe_small());
  rt::Image products = apply(*prewitt, "aLive_PrewittProducts", grey);
  rt::Image want(grey.width, grey.height, 4), response(grey.width, grey.height, 4);
  for (uint32_t y = 0; y < grey.height; ++y)
    for (uint32_t x = 0; x < grey.width; ++x) {
      auto g = [&](int dx, int dy) { return clamped(grey, int(x) + dx, int(y) + dy, 0); };
      float ix = ((g(1, -1) + g(1, 0) + g(1, 1)) - (g(-1, -1) + g(-1, 0) + g(-1, 1))) / 6;
      float iy = ((g(-1, 1) + g(0, 1) + g(1, 1)) - (g(-1, -1) + g(0, -1) + g(1, -1))) / 6;
      want.at(x, y, 0) = ix * ix;
      want.at(x, y, 1) = iy * iy;
      want.at(x, y, 2) = ix * iy;
      want.at(x, y, 3) = 1;
      // c = det - k trace^2 with k = 0.04 (eq. 4.14/4.15 with det and trace the right way round).
      float det = ix * ix * iy * iy - ix * iy * ix * iy, tr = ix * ix + iy * iy;
      float c = det - 0.04f * tr * tr;
      response.at(x, y, 0) = response.at(x, y, 1) = response.at(x, y, 2) = c;
      response.at(x, y, 3) = 1;
    }
  // Products of differences of values in 0..1: float rounding only.
  EXPECT_EQ(fx9_test::compare_images(products, want, 1e-6f, 0, "thesis_prewitt"), "");
  rt::Image corners = apply(*harris, "aLive_Cornerness", products);
  EXPECT_EQ(fx9_test::compare_images(corners, response, 1e-7f, 0, "thesis_harris"), "");
}

// Non-maximal suppression (aLive_CornerSelection) in the thesis's square window and in the
// circle it recommended, radius 2 and 3, against the same rule on the CPU: a corner is above
// the threshold and no neighbour in the window beats it (ties go to the top-left), with the
// sampler's clamped borders. The result is binary, so it must match exactly.
TEST_P(Thesis, NonMaximalSuppressionInSquareAndCircularWindows) {
  auto harris = load("harris.fx");
  ASSERT_TRUE(harris);
  rt::Image c(23, 19, 4);
  uint32_t state = 12345;
  for (uint32_t y = 0; y < c.height; ++y)
    for (uint32_t x = 0; x < c.width; ++x) {
      state = state * 1664525u + 1013904223u;
      float v = float(state >> 8) / float(1 << 24) * 1e-4f;  // 0..1e-4, threshold 5e-6
      for (uint32_t ch = 0; ch < 3; ++ch) c.at(x, y, ch) = v;
      c.at(x, y, 3) = 1;
    }
  for (int radius : {2, 3})
    for (bool circle : {true, false}) {
      ASSERT_TRUE(harris->set_float(harris->parameter_by_name(rt::kNoHandle, "nmsRadius"),
                                    float(radius)).ok);
      ASSERT_TRUE(
          harris->set_bool(harris->parameter_by_name(rt::kNoHandle, "nmsCircle"), circle).ok);
      rt::Image got = apply(*harris, "aLive_CornerSelection", c);
      rt::Image want(c.width, c.height, 4);
      size_t corners = 0;
      for (uint32_t y = 0; y < c.height; ++y)
        for (uint32_t x = 0; x < c.width; ++x) {
          float centre = c.at(x, y, 0);
          bool corner = centre > 5e-6f;
          for (int dy = -radius; dy <= radius; ++dy)
            for (int dx = -radius; dx <= radius; ++dx) {
              if ((dx == 0 && dy == 0) ||
                  (circle && dx * dx + dy * dy > radius * (radius + 0.5)))
                continue;
              float n = clamped(c, int(x) + dx, int(y) + dy, 0);
              bool beats = (dy < 0 || (dy == 0 && dx < 0)) ? n >= centre : n > centre;
              corner = corner && !beats;
            }
          for (uint32_t ch = 0; ch < 3; ++ch) want.at(x, y, ch) = corner ? 1.0f : 0.0f;
          want.at(x, y, 3) = 1;
          corners += corner;
        }
      EXPECT_GT(corners, 3u);
      EXPECT_EQ(fx9_test::compare_images(got, want, 0.0f, 0,
                                         "thesis_nms_r" + std::to_string(radius) +
                                             (circle ? "_circle" : "_square")),
                "");
    }
}

TEST_P(Thesis, DistortionCorrectionMatchesTheReverseMapping) {
  auto e = load("undistort.fx");
  ASSERT_TRUE(e);
  rt::Image src;
  ASSERT_EQ(rt::read_image(fx9_test::source_path("data/left01.jpg"), src), "");
  // left_intrinsics.yml's calibration is the effect's default: K for 640x480 and (k1, k2, p1, p2,
  // k3).
  rt::Image got = apply(*e, "aLive_DistortionCorrection", src);
  const double fx = 535.91573, fy = 535.91573, cx = 342.28315, cy = 235.57083;
  const double k1 = -0.26637261, k2 = -0.03858890, k3 = 0.23839153, p1 = 0.00178319,
               p2 = -0.00028122;
  rt::Image g4 = src.with_channels(4);
  rt::Image want(src.width, src.height, 4);
  for (uint32_t y = 0; y < src.height; ++y)
    for (uint32_t x = 0; x < src.width; ++x) {
      double ux = (x - cx) / fx, uy = (y - cy) / fy;  // D3D9 pixel centres, exactly
      double r2 = ux * ux + uy * uy, radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
      double dx = ux * radial + 2 * p1 * ux * uy + p2 * (r2 + 2 * ux * ux);
      double dy = uy * radial + p1 * (r2 + 2 * uy * uy) + 2 * p2 * ux * uy;
      double sx = dx * fx + cx, sy = dy * fy + cy;  // source pixel, integer centres
      int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
      double ax = sx - x0, ay = sy - y0;
      auto texel = [&](int tx, int ty, uint32_t c) {
        return (tx < 0 || ty < 0 || tx >= int(src.width) || ty >= int(src.height))
                   ? 0.0
                   : double(g4.at(uint32_t(tx), uint32_t(ty), c));
      };
      for (uint32_t c = 0; c < 3; ++c)
        want.at(x, y, c) =
            float((texel(x0, y0, c) * (1 - ax) + texel(x0 + 1, y0, c) * ax) * (1 - ay) +
                  (texel(x0, y0 + 1, c) * (1 - ax) + texel(x0 + 1, y0 + 1, c) * ax) * ay);
      want.at(x, y, 3) = 1;
    }
  // Bilinear weights are 8-bit in llvmpipe: up to 2/256 of the local step (neighbouring pixels
  // of this image differ by at most ~0.6, measured); and the shader works in float, the
  // reference in double: positions differ by ~1e-4 px. 1.5/256 everywhere but 0.1 % of pixels
  // (chessboard edges at the image border where the step is largest).
  EXPECT_EQ(fx9_test::compare_images(got, want, 1.5f / 256, 0.001f, "thesis_undistort"), "");
  double mean = 0;
  for (uint32_t y = 0; y < got.height; ++y)
    for (uint32_t x = 0; x < got.width; ++x) mean += got.at(x, y, 0);
  EXPECT_GT(mean / (got.width * got.height), 0.2) << "the corrected image is not blank";
}

INSTANTIATE_TEST_SUITE_P(Devices, Thesis,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
