// Camera model and lens distortion against independently constructed cameras and formulas.
#include <gtest/gtest.h>

#include <random>

#include "hostmath/camera.h"
#include "hostmath/distortion.h"

namespace {

using namespace hostmath;

Pose some_pose() {
  return {rotation_from_vector(Vec3(0.1, -0.25, 0.05)), Vec3(-120, 15, 40)};
}

TEST(Camera, DecomposesProjectionIntoKRtAndCentre) {
  Mat3 K = intrinsic_matrix(820, 790, 330, 250, 1.5);
  Pose pose = some_pose();
  // Any non-zero scale, including a negative one, is the same camera.
  Mat34 P = -3.7 * projection_matrix(K, pose);
  auto d = decompose_projection(P);
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_LT((d->K - K).norm(), 1e-9);
  EXPECT_LT((d->pose.R - pose.R).norm(), 1e-12);
  EXPECT_LT((d->pose.t - pose.t).norm(), 1e-9);
  Vec3 centre = -pose.R.transpose() * pose.t;
  EXPECT_LT((d->centre - centre).norm(), 1e-9);
  EXPECT_LT((*optical_centre(P) - centre).norm(), 1e-9);
  EXPECT_NEAR((P * centre.homogeneous()).norm(), 0, 1e-9);
}

TEST(Camera, ProjectsAndTriangulates) {
  Mat3 K = intrinsic_matrix(700, 700, 320, 240);
  Mat34 P1 = projection_matrix(K, Pose{});
  Mat34 P2 = projection_matrix(K, some_pose());
  Vec3 X(30, -20, 900);
  Vec2 x1 = project(P1, X), x2 = project(P2, X);
  EXPECT_NEAR(x1.x(), 320 + 700 * 30 / 900.0, 1e-9);
  auto T = triangulate(P1, P2, x1, x2);
  ASSERT_TRUE(T.ok()) << T.error();
  EXPECT_LT((*T - X).norm(), 1e-7);
  EXPECT_GT(depth(P1, X), 0);
  EXPECT_LT(depth(P1, Vec3(0, 0, -5)), 0);
  EXPECT_GT(depth(-P1, X), 0);  // the sign of P does not change which side is in front
}

TEST(Camera, DegenerateInputsAreErrors) {
  Mat34 at_infinity = Mat34::Zero();
  at_infinity(0, 0) = at_infinity(1, 1) = 1;
  at_infinity(2, 3) = 1;
  EXPECT_NE(decompose_projection(at_infinity).error().find("singular"), std::string::npos);
  EXPECT_FALSE(optical_centre(at_infinity).ok());
  Mat34 P = projection_matrix(intrinsic_matrix(700, 700, 320, 240), Pose{});
  auto same = triangulate(P, P, Vec2(300, 200), Vec2(300, 200));
  EXPECT_NE(same.error().find("same centre"), std::string::npos);
  EXPECT_NE(inverse_intrinsics(intrinsic_matrix(0, 700, 320, 240)).error().find("singular"),
            std::string::npos);
}

TEST(Camera, RodriguesRoundTrips) {
  Vec3 r(0.3, -1.2, 0.7);
  EXPECT_LT((vector_from_rotation(rotation_from_vector(r)) - r).norm(), 1e-12);
  EXPECT_NEAR(rotation_from_vector(r).determinant(), 1, 1e-12);
  EXPECT_EQ(rotation_from_vector(Vec3::Zero()), Mat3::Identity());
}

TEST(Distortion, MatchesOpenCVsModel) {
  // OpenCV's documented model, written out independently.
  Distortion d{-0.26637261, -0.03858890, 0.00178319, -0.00028122, 0.23839153};  // left_intrinsics
  double x = 0.31, y = -0.22, r2 = x * x + y * y;
  double radial = 1 + d.k1 * r2 + d.k2 * r2 * r2 + d.k3 * r2 * r2 * r2;
  Vec2 expected(x * radial + 2 * d.p1 * x * y + d.p2 * (r2 + 2 * x * x),
                y * radial + d.p1 * (r2 + 2 * y * y) + 2 * d.p2 * x * y);
  EXPECT_LT((distort_normalized(Vec2(x, y), d) - expected).norm(), 1e-15);
  // The thesis's radial model is the p = 0 case: md = (1 + k1 r^2 + k2 r^4 + k3 r^6) mu.
  Distortion radial_only{0.1, -0.02, 0, 0, 0.003};
  Vec2 p(0.4, 0.3);
  double rr = p.squaredNorm();
  EXPECT_LT((distort_normalized(p, radial_only) - p * (1 + 0.1 * rr - 0.02 * rr * rr + 0.003 * rr * rr * rr)).norm(), 1e-15);
}

TEST(Distortion, UndistortInvertsDistortAcrossTheImage) {
  Mat3 K = intrinsic_matrix(535.91573, 535.91573, 342.28315, 235.57083);
  Distortion d{-0.26637261, -0.03858890, 0.00178319, -0.00028122, 0.23839153};
  double worst = 0;
  for (int y = 0; y < 480; y += 16)
    for (int x = 0; x < 640; x += 16) {
      auto ideal = undistort_pixel(K, d, Vec2(x, y));
      ASSERT_TRUE(ideal.ok()) << x << "," << y << ": " << ideal.error();
      worst = std::max(worst, (distort_pixel(K, d, *ideal) - Vec2(x, y)).norm());
    }
  EXPECT_LT(worst, 1e-6);  // px, the whole 640x480 image incl. its corners
  EXPECT_EQ(*undistort_normalized(Vec2(0.2, 0.1), Distortion{}), Vec2(0.2, 0.1));
}

TEST(Distortion, OutsideTheInvertibleRegionIsAnError) {
  // With k1 < 0 alone the model folds back at r^2 = -1/(3 k1): points beyond the fold's image
  // have no preimage.
  Distortion d{-0.5, 0, 0, 0, 0};
  auto far = undistort_normalized(Vec2(2.0, 0), d);
  EXPECT_FALSE(far.ok());
  EXPECT_NE(far.error().find("did not converge"), std::string::npos);
}

}  // namespace
