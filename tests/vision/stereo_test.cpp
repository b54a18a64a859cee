// effects/stereo.fx through StereoMatcher: exact disparities on a synthetic random-dot pair
// (planes crossing the four-disparity packing), and bad-pixel rates on the real Middlebury
// pairs against their ground truth.
#include <gtest/gtest.h>

#include <random>

#include "render_fixture.h"
#include "runtime/renderer.h"
#include "stereo_data.h"
#include "vision/stereo_matcher.h"
#include "vision/view_synthesizer.h"

namespace {

using namespace vision;

class Stereo : public fx9_test::OSMesaTest {
 protected:
  rt::Image match(const rt::Image& l, const rt::Image& r, const StereoOptions& o) {
    std::string e;
    auto m = StereoMatcher::create(*renderer_, FX9_EFFECTS_DIR, l.width, l.height, e);
    EXPECT_TRUE(m) << e;
    rt::Image d;
    if (m) {
      EXPECT_EQ(m->match(l, r, o, d), "");
    }
    return d;
  }
};

// Random dots; the right view sees the background at disparity 7 and a square at 13 (both the
// last or first of a packed plane, so sub-pixel refinement needs its neighbour from the next or
// previous plane).
TEST_F(Stereo, RandomDotPlanesComeBackExactly) {
  const uint32_t w = 96, h = 64;
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0, 1);
  rt::Image left(w, h, 1), right(w, h, 1);
  for (float& v : left.data) v = u(rng);
  auto truth = [&](uint32_t x, uint32_t y) {
    return (x >= 40 && x < 70 && y >= 20 && y < 44) ? 12 : 7;
  };
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) right.at(x, y, 0) = u(rng);
  // Right pixel x shows the left pixel x + d of the surface seen there (front-most wins).
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (int d : {12, 7}) {
        uint32_t xl = x + uint32_t(d);
        if (xl < w && truth(xl, y) == d) {
          right.at(x, y, 0) = left.at(xl, y, 0);
          break;
        }
      }
  StereoOptions o;
  o.disparities = 16, o.radius = 2;
  rt::Image d = match(left, right, o);
  ASSERT_EQ(d.width, w);
  int wrong = 0, checked = 0;
  for (uint32_t y = 4; y + 4 < h; ++y)
    for (uint32_t x = 20; x + 4 < w; ++x) {
      // Away from the square's edges, where windows straddle two depths.
      bool near_edge = x + 4 >= 40 && x <= 74 && y + 4 >= 20 && y <= 48 &&
                       !(x >= 44 && x < 66 && y >= 24 && y < 40);
      if (near_edge) continue;
      ++checked;
      wrong += std::abs(d.at(x, y, 0) - float(truth(x, y))) > 0.25f;
    }
  EXPECT_GT(checked, 3000);
  EXPECT_EQ(wrong, 0) << "of " << checked;
}

TEST_F(Stereo, MiddleburyAloeAndMotorcycleAgainstGroundTruth) {
  struct Case {
    const char *left, *right, *gt;
    uint32_t width, height;
    int disparities;
    double gt_scale, max_bad1, max_bad2;
  } cases[] = {
      // Aloe at a third (1282x1110 -> 427x370), its 8-bit GT likewise (x 255 / 3).
      {"aloeL.jpg", "aloeR.jpg", "aloeGT.png", 427, 370, 72, 255.0 / 3, 0.12, 0.09},
      {"motorcycle_left.png", "motorcycle_right.png", "motorcycleGT.pfm", 741, 500, 64, 1.0, 0.14,
       0.12},
  };
  for (const Case& c : cases) {
    rt::Image l = load(c.left), r = load(c.right), gt = load(c.gt);
    if (l.width != c.width)
      l = resize_image(l, c.width, c.height), r = resize_image(r, c.width, c.height);
    StereoOptions o;
    o.disparities = c.disparities;
    DisparityQuality q = disparity_quality(match(l, r, o), gt, c.gt_scale);
    std::printf("%s: bad > 1 px %.2f %%, > 2 px %.2f %%, mean error %.2f px (%zu pixels with GT)\n",
                c.left, 100 * q.bad1, 100 * q.bad2, q.mean_error, q.pixels);
    EXPECT_LT(q.bad1, c.max_bad1) << c.left;
    EXPECT_LT(q.bad2, c.max_bad2) << c.left;
    EXPECT_GT(q.pixels, size_t(c.width * c.height * 9 / 10));
  }
}

// The left camera's view warped to the right camera (alpha 1) against the real right image;
// what the left camera cannot see (the disparity range at the right edge) is left out.
TEST_F(Stereo, SynthesizedViewAtAlphaOneLooksLikeTheRightImage) {
  const uint32_t w = 427, h = 370;
  const int n = 72;
  rt::Image l = resize_image(load("aloeL.jpg"), w, h), r = resize_image(load("aloeR.jpg"), w, h);
  std::string e;
  auto matcher = StereoMatcher::create(*renderer_, FX9_EFFECTS_DIR, w, h, e);
  ASSERT_TRUE(matcher) << e;
  auto synthesizer = ViewSynthesizer::create(*renderer_, FX9_EFFECTS_DIR, w, h, e);
  ASSERT_TRUE(synthesizer) << e;
  StereoOptions o;
  o.disparities = n, o.right_view = true;
  rt::Image d;
  ASSERT_EQ(matcher->match(l, r, o, d), "");
  SynthesisOptions so;
  so.alpha = 1, so.use_right = false;
  ASSERT_EQ(synthesizer->render(*matcher, n, so), "");
  double warped = psnr(synthesizer->read_back(), r, n), unwarped = psnr(l, r, n);
  // Both cameras at alpha 1 give the right image back (its own pixels, unmoved).
  so.use_right = true;
  ASSERT_EQ(synthesizer->render(*matcher, n, so), "");
  double both = psnr(synthesizer->read_back(), r, n);
  // Halfway, from both: between the two, closer to each than they are to each other.
  so.alpha = 0.5f;
  ASSERT_EQ(synthesizer->render(*matcher, n, so), "");
  rt::Image middle = synthesizer->read_back();
  std::printf(
      "alpha 1 from the left camera vs the right image: %.2f dB (the left image itself: %.2f dB); "
      "from both: %.2f dB; alpha 0.5 vs left %.2f dB, vs right %.2f dB\n",
      warped, unwarped, both, psnr(middle, l, n), psnr(middle, r, n));
  EXPECT_GT(warped, 22.0);
  EXPECT_GT(warped, unwarped + 6.0);
  EXPECT_GT(both, 35.0);  // measured 40.3: bilinear resampling where the left view is nearer
  EXPECT_GT(psnr(middle, l, n), unwarped);
  EXPECT_GT(psnr(middle, r, n), unwarped);
}

TEST_F(Stereo, BadInputIsAnError) {
  rt::Image l(32, 16, 1), r(32, 16, 1), d;
  std::string e;
  auto m = StereoMatcher::create(*renderer_, FX9_EFFECTS_DIR, 32, 16, e);
  ASSERT_TRUE(m) << e;
  StereoOptions o;
  o.disparities = 0;
  EXPECT_NE(m->match(l, r, o, d).find("disparities must lie in 1..31"), std::string::npos);
  o.disparities = 32;
  EXPECT_NE(m->match(l, r, o, d).find("32 pixels wide"), std::string::npos);
  o.disparities = 8;
  EXPECT_NE(m->match(rt::Image(16, 16, 1), r, o, d).find("made for 32x16"), std::string::npos);
}

}  // namespace
