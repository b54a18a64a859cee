// The geometry on the real opencv-doc chessboard stereo pairs (data/): detection, calibration,
// F, RANSAC, rectification and corner matching.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hostmath/epipolar.h"
#include "hostmath/matching.h"
#include "hostmath/rectify.h"
#include "stereo_data.h"

namespace {

using namespace hostmath;
using fx9test::detected_stereo_corners;
using fx9test::stereo_calibration;

using fx9test::undistorted_correspondences;

TEST(StereoData, EveryBoardIsFoundInBothCameras) {
  const auto& c = detected_stereo_corners();
  ASSERT_EQ(c.left.size(), 13u);
  ASSERT_EQ(c.right.size(), 13u);
  for (size_t v = 0; v < 13; ++v) {
    ASSERT_EQ(c.left[v].size(), 54u);
    // Same labels in both cameras: the pair is nearly rectified (R ~ 0.3 degrees), so the
    // same corner sits on about the same row and to the left in the right image.
    for (size_t i = 0; i < 54; ++i) {
      EXPECT_NEAR(c.left[v][i].y(), c.right[v][i].y(), 25) << "view " << v << " corner " << i;
      EXPECT_GT(c.left[v][i].x(), c.right[v][i].x()) << "view " << v << " corner " << i;
    }
  }
}

TEST(StereoData, LeftCalibrationLandsNearTheShippedOne) {
  const auto& s = stereo_calibration();
  // data/left_intrinsics.yml: OpenCV's calibration of the same 13 left views (with fx = fy
  // fixed, flags 2, and OpenCV's corners, whose view 02 reprojects at 1.18 px).
  const Mat3 shipped = intrinsic_matrix(535.91573, 535.91573, 342.28315, 235.57083);
  // Tolerances: 1 % on the focal length and 4 px on the principal point. Two calibrations of
  // the same views with other corner detectors and the aspect ratio free differ by about this
  // much (OpenCV on its own corners gives fx 536.1, on ours 533.0, identical to ours).
  EXPECT_NEAR(s.first.K(0, 0), shipped(0, 0), 0.01 * shipped(0, 0));
  EXPECT_NEAR(s.first.K(1, 1), shipped(1, 1), 0.01 * shipped(1, 1));
  EXPECT_NEAR(s.first.K(0, 2), shipped(0, 2), 4.0);
  EXPECT_NEAR(s.first.K(1, 2), shipped(1, 2), 4.0);
  EXPECT_NEAR(s.first.distortion.k1, -0.266, 0.03);  // the dominant radial term
  // Our corners reproject better than the 0.39 px of the shipped calibration.
  EXPECT_LT(s.first.rms, 0.3);
  EXPECT_LT(s.second.rms, 0.3);
  EXPECT_LT(s.rms, 0.3);
  // The rig: an 83.6 mm baseline along -x (the second camera on the right), R near identity.
  EXPECT_NEAR(s.relative.t.norm(), 83.6, 2.0);
  EXPECT_LT(s.relative.t.x(), -80);
  EXPECT_LT(vector_from_rotation(s.relative.R).norm(), 0.02);  // ~0.5 degrees
}

TEST(StereoData, FundamentalMatrixFitsTheCorners) {
  std::vector<Vec2> a, b;
  undistorted_correspondences(a, b);
  auto F = fundamental_eight_point(a, b);
  ASSERT_TRUE(F.ok()) << F.error();
  double d = mean_epipolar_distance(*F, a, b);
  EXPECT_LT(d, 0.5);
  // And the calibrated F (from R, T, K) agrees with the data nearly as well.
  EXPECT_LT(mean_epipolar_distance(stereo_calibration().F, a, b), 0.5);
  std::printf("mean epipolar distance: eight-point %.3f px, calibrated %.3f px over %zu points\n", d,
              mean_epipolar_distance(stereo_calibration().F, a, b), a.size());
}

// The corners' localisation limits the rig's epipolar residual: refined again in a window sized
// by the board (refine_board), the 13 views' calibrated F leaves a mean under 0.10 px (0.117 px
// with the detection window alone).
TEST(StereoData, CornersAreLocalisedToATenthOfAPixel) {
  std::vector<Vec2> a, b;
  undistorted_correspondences(a, b);
  double d = mean_epipolar_distance(stereo_calibration().F, a, b);
  EXPECT_LT(d, 0.10);
  std::printf("calibrated epipolar distance: mean %.3f px over %zu corners\n", d, a.size());
}

TEST(StereoData, RansacRecoversTheCornersAmongThirtyPercentOutliers) {
  std::vector<Vec2> a, b;
  undistorted_correspondences(a, b);
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> ux(0, 640), uy(0, 480);
  std::vector<bool> outlier(a.size(), false);
  std::vector<size_t> order(a.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  for (size_t k = 0; k < a.size() * 3 / 10; ++k) b[order[k]] = Vec2(ux(rng), uy(rng)), outlier[order[k]] = true;
  RansacOptions options;
  options.threshold_px = 1.0;
  auto r = fundamental_ransac(a, b, options);
  ASSERT_TRUE(r.ok()) << r.error();
  size_t inliers = 0, recovered = 0;
  for (size_t i = 0; i < a.size(); ++i) inliers += !outlier[i], recovered += r->inliers[i] && !outlier[i];
  EXPECT_GE(double(recovered), 0.95 * double(inliers)) << recovered << " of " << inliers;
  std::vector<Vec2> ia, ib;
  for (size_t i = 0; i < a.size(); ++i)
    if (!outlier[i]) ia.push_back(a[i]), ib.push_back(b[i]);
  EXPECT_LT(mean_epipolar_distance(r->F, ia, ib), 0.5);
}

TEST(StereoData, RectifiedCornersShareRows) {
  const auto& c = detected_stereo_corners();
  const auto& s = stereo_calibration();
  auto r = rectify_calibrated(s);
  ASSERT_TRUE(r.ok()) << r.error();
  double sum = 0, worst = 0;
  size_t n = 0;
  for (size_t v = 0; v < c.left.size(); ++v)
    for (size_t i = 0; i < c.left[v].size(); ++i, ++n) {
      Vec2 a = *raw_to_rectified_pixel(r->T1, s.first.K, s.first.distortion, c.left[v][i]);
      Vec2 b = *raw_to_rectified_pixel(r->T2, s.second.K, s.second.distortion, c.right[v][i]);
      sum += std::abs(a.y() - b.y());
      worst = std::max(worst, std::abs(a.y() - b.y()));
      // The fused backward map finds the raw pixel again.
      EXPECT_LT((rectified_to_raw_pixel(r->rectified_to_original1(), s.first.K, s.first.distortion, a) -
                 c.left[v][i]).norm(), 1e-6);
    }
  double mean = sum / double(n);
  std::printf("rectified vertical disparity: mean %.3f px, max %.3f px over %zu corners\n", mean,
              worst, n);
  EXPECT_LT(mean, 0.5);
  EXPECT_LT(worst, 2.0);
}

// What share of the rectified view shows raw pixels, and what share of the raw border is in
// view, for one camera of a rectification.
struct ViewCoverage {
  double valid_fraction, border_in_view;
};
ViewCoverage coverage(const Mat3& T, const Mat3& K, const Distortion& d) {
  const int w = 640, h = 480;
  Mat3 back = T.inverse();
  int valid = 0, total = 0;
  for (int y = 0; y < h; y += 4)
    for (int x = 0; x < w; x += 4, ++total) {
      Vec2 raw = rectified_to_raw_pixel(back, K, d, Vec2(x, y));
      valid += raw.x() >= -0.5 && raw.y() >= -0.5 && raw.x() <= w - 0.5 && raw.y() <= h - 0.5;
    }
  int in_view = 0, border = 0;
  for (int i = 0; i <= 100; ++i)
    for (Vec2 p : {Vec2(0, i * 4.79), Vec2(639, i * 4.79), Vec2(i * 6.39, 0), Vec2(i * 6.39, 479)}) {
      Vec2 q = *raw_to_rectified_pixel(T, K, d, p);
      in_view += q.x() >= -0.5 && q.y() >= -0.5 && q.x() <= w - 0.5 && q.y() <= h - 0.5;
      ++border;
    }
  return {double(valid) / total, double(in_view) / border};
}

TEST(StereoData, AlphaZeroShowsOnlyValidPixelsAlphaOneKeepsThemAll) {
  const auto& s = stereo_calibration();
  auto r = rectify_calibrated(s);
  ASSERT_TRUE(r.ok());
  double previous_scale = 1e9;
  for (double alpha : {0.0, 0.5, 1.0}) {
    auto f = fit_rectified_view(*r, s.first.K, s.first.distortion, s.second.K, s.second.distortion,
                                fx9test::kImageSize, alpha);
    ASSERT_TRUE(f.ok()) << f.error();
    ViewCoverage c1 = coverage(f->T1, s.first.K, s.first.distortion);
    ViewCoverage c2 = coverage(f->T2, s.second.K, s.second.distortion);
    std::printf("alpha %.1f: focal %.1f px, valid view %.1f %% / %.1f %%, raw border in view %.1f %% / %.1f %%\n",
                alpha, f->A1(0, 0), 100 * c1.valid_fraction, 100 * c2.valid_fraction,
                100 * c1.border_in_view, 100 * c2.border_in_view);
    if (alpha == 0.0) {
      EXPECT_EQ(c1.valid_fraction, 1.0);
      EXPECT_EQ(c2.valid_fraction, 1.0);
    }
    if (alpha == 1.0) {
      EXPECT_EQ(c1.border_in_view, 1.0);
      EXPECT_EQ(c2.border_in_view, 1.0);
    }
    EXPECT_LT(f->A1(0, 0), previous_scale);  // zooms out as alpha grows
    previous_scale = f->A1(0, 0);
    // Rows stay shared: the same corner lands on the same row, scaled with the view.
    const auto& c = detected_stereo_corners();
    double sum = 0;
    size_t n = 0;
    for (size_t v = 0; v < c.left.size(); ++v)
      for (size_t i = 0; i < c.left[v].size(); ++i, ++n)
        sum += std::abs(raw_to_rectified_pixel(f->T1, s.first.K, s.first.distortion, c.left[v][i])->y() -
                        raw_to_rectified_pixel(f->T2, s.second.K, s.second.distortion, c.right[v][i])->y());
    EXPECT_LT(sum / double(n), 0.2 * f->A1(0, 0) / r->A1(0, 0));
  }
  EXPECT_FALSE(fit_rectified_view(*r, s.first.K, s.first.distortion, s.second.K, s.second.distortion,
                                  fx9test::kImageSize, 1.5).ok());
}

TEST(StereoData, AScaledCalibrationFitsTheResampledCorners) {
  // The corners of the 640x480 views, moved to 450x375 pixels (centres kept), must fit the
  // scaled calibration's epipolar geometry as the originals fit the original.
  const auto& s = stereo_calibration();
  StereoCalibration half = scale_calibration(s, {450, 375});
  const double sx = 450.0 / 640, sy = 375.0 / 480;
  auto scaled = [&](const Vec2& p) { return Vec2((p.x() + 0.5) * sx - 0.5, (p.y() + 0.5) * sy - 0.5); };
  const auto& c = detected_stereo_corners();
  double original = 0, resampled = 0;
  size_t n = 0;
  for (size_t v = 0; v < c.left.size(); ++v)
    for (size_t i = 0; i < c.left[v].size(); ++i, ++n) {
      auto a = undistort_pixel(s.first.K, s.first.distortion, c.left[v][i]);
      auto b = undistort_pixel(s.second.K, s.second.distortion, c.right[v][i]);
      auto a2 = undistort_pixel(half.first.K, half.first.distortion, scaled(c.left[v][i]));
      auto b2 = undistort_pixel(half.second.K, half.second.distortion, scaled(c.right[v][i]));
      ASSERT_TRUE(a.ok() && b.ok() && a2.ok() && b2.ok());
      original += epipolar_line_distance(s.F, *a, *b);
      resampled += epipolar_line_distance(half.F, *a2, *b2);
    }
  EXPECT_EQ(half.first.size.width, 450);
  EXPECT_NEAR(resampled / n, original / n * (sx + sy) / 2, 0.02);  // px, shrunk with the image
}

TEST(StereoData, NccMatchesCornersBothWays) {
  // Thesis 5.4 on the rectified Middlebury Aloe pair (data/aloeL.jpg, aloeR.jpg): corners of
  // each image matched by NCC with the two-way check, searched over the whole disparity range
  // and, deliberately, over +-40 rows. The pair is rectified, so a correct match lies on its
  // row: the share of matches within 2 px of it (integer corner positions) measures the
  // matcher. Measured: 81 matches, 71 on their row (88 %); the rest is what RANSAC is for.
  GreyImage left = fx9test::load_grey(fx9test::data_path("aloeL.jpg"));
  GreyImage right = fx9test::load_grey(fx9test::data_path("aloeR.jpg"));
  auto c1 = detect_corners(left, 400, 12), c2 = detect_corners(right, 400, 12);
  ASSERT_GE(c1.size(), 300u);
  MatchOptions options;
  options.min_dx = -260, options.max_dx = 0, options.max_dy = 40;  // GT disparities 43..211
  options.min_correlation = 0.9;
  auto matches = match_corners_ncc(left, c1, right, c2, options);
  size_t on_row = 0;
  std::vector<int> partner_used(c2.size(), 0);
  for (const CornerMatch& m : matches) {
    on_row += std::abs(c1[size_t(m.first)].y() - c2[size_t(m.second)].y()) <= 2.0;
    EXPECT_EQ(partner_used[size_t(m.second)]++, 0);  // two-way: one-to-one
    EXPECT_GE(m.correlation, options.min_correlation);
  }
  std::printf("NCC matches: %zu of %zu corners, %zu on their row\n", matches.size(), c1.size(), on_row);
  EXPECT_GE(matches.size(), 60u);
  EXPECT_GE(double(on_row), 0.8 * double(matches.size()));
}

}  // namespace
