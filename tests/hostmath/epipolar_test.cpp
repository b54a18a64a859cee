// Two-view geometry on synthetic scenes whose true F, E, (R, t) and focal lengths are known.
#include <gtest/gtest.h>

#include <random>

#include "hostmath/epipolar.h"
#include "hostmath/rectify.h"

namespace {

using namespace hostmath;

struct Scene {
  Mat3 K1, K2;
  Pose pose;  // camera 1 -> camera 2
  std::vector<Vec3> X;
  std::vector<Vec2> x1, x2;
  Mat34 P1() const { return projection_matrix(K1, Pose{}); }
  Mat34 P2() const { return projection_matrix(K2, pose); }
};

Scene make_scene(Mat3 K1, Mat3 K2, Pose pose, int n = 60, double noise_px = 0, unsigned seed = 7) {
  Scene s{K1, K2, pose, {}, {}, {}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> noise(0, noise_px > 0 ? noise_px : 1);
  for (int i = 0; i < n; ++i) {
    Vec3 X(400 * u(rng), 300 * u(rng), 1200 + 400 * u(rng));  // a volume, not a plane
    s.X.push_back(X);
    Vec2 a = project(s.P1(), X), b = project(s.P2(), X);
    if (noise_px > 0) a += Vec2(noise(rng), noise(rng)), b += Vec2(noise(rng), noise(rng));
    s.x1.push_back(a);
    s.x2.push_back(b);
  }
  return s;
}

Scene default_scene(int n = 60, double noise = 0) {
  return make_scene(intrinsic_matrix(700, 690, 320, 240), intrinsic_matrix(710, 705, 330, 235),
                    {rotation_from_vector(Vec3(0.02, -0.15, 0.03)), Vec3(-150, 8, 20)}, n, noise);
}

double relative_difference(Mat3 a, Mat3 b) {  // up to scale and sign
  a /= a.norm();
  b /= b.norm();
  return std::min((a - b).norm(), (a + b).norm());
}

TEST(EightPoint, RecoversTheTrueFundamentalMatrix) {
  Scene s = default_scene();
  auto F = fundamental_eight_point(s.x1, s.x2);
  ASSERT_TRUE(F.ok()) << F.error();
  Mat3 truth = *fundamental_from_projections(s.P1(), s.P2());
  EXPECT_LT(relative_difference(*F, truth), 1e-9);
  EXPECT_NEAR(F->norm(), 1, 1e-12);
  EXPECT_LT(mean_epipolar_distance(*F, s.x1, s.x2), 1e-8);
  Eigen::JacobiSVD<Mat3> svd(*F);
  EXPECT_LT(svd.singularValues()(2), 1e-12);  // rank 2
  // F is also E's image: E = K2^T F K1 equals [t]x R up to scale.
  Mat3 E = *essential_from_fundamental(*F, s.K1, s.K2);
  EXPECT_LT(relative_difference(E, cross_matrix(s.pose.t) * s.pose.R), 1e-8);
}

TEST(EightPoint, WithNoiseTheResidualIsTheNoise) {
  Scene s = default_scene(200, 0.5);
  auto F = fundamental_eight_point(s.x1, s.x2);
  ASSERT_TRUE(F.ok());
  double d = mean_epipolar_distance(*F, s.x1, s.x2);
  // Both points carry N(0, 0.5) per coordinate, so a point-to-line distance has sigma ~0.71 px
  // and mean ~0.56 px (0.71 sqrt(2 / pi)); the fit absorbs a little of it.
  EXPECT_LT(d, 0.62);
  EXPECT_GT(d, 0.45);
}

TEST(EightPoint, DegenerateInputsAreErrors) {
  Scene s = default_scene(7);
  EXPECT_NE(fundamental_eight_point(s.x1, s.x2).error().find("at least 8"), std::string::npos);
  std::vector<Vec2> same(10, Vec2(3, 4)), line, spread;
  for (int i = 0; i < 10; ++i) line.emplace_back(i, 2 * i + 1), spread.emplace_back(i * i % 7, i);
  EXPECT_NE(fundamental_eight_point(same, spread).error().find("coincide"), std::string::npos);
  EXPECT_NE(fundamental_eight_point(spread, line).error().find("collinear"), std::string::npos);
  // The same centre: the views differ by a rotation only, so a homography relates them.
  Scene rotation_only = make_scene(intrinsic_matrix(700, 700, 320, 240),
                                   intrinsic_matrix(700, 700, 320, 240),
                                   {rotation_from_vector(Vec3(0.05, 0.1, 0)), Vec3::Zero()});
  EXPECT_NE(fundamental_eight_point(rotation_only.x1, rotation_only.x2).error().find("rank < 8"),
            std::string::npos);
  EXPECT_NE(fundamental_from_projections(rotation_only.P1(), rotation_only.P2()).error().find("same centre"),
            std::string::npos);
  std::vector<Vec2> short_list(5, Vec2(1, 1));
  EXPECT_NE(fundamental_eight_point(s.x1, short_list).error().find("differ in length"), std::string::npos);
}

TEST(Ransac, RecoversInliersAmongThirtyPercentOutliers) {
  Scene s = default_scene(300, 0.3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(0, 640), uy(0, 480);
  std::vector<bool> truly_inlier(s.x1.size(), true);
  for (size_t i = 0; i < s.x1.size(); i += 10)  // 3 in 10
    for (size_t k = i; k < i + 3; ++k) s.x2[k] = Vec2(ux(rng), uy(rng)), truly_inlier[k] = false;
  RansacOptions options;
  options.threshold_px = 1.5;
  for (EpipolarMetric metric : {EpipolarMetric::Sampson, EpipolarMetric::Symmetric}) {
    options.metric = metric;
    auto r = fundamental_ransac(s.x1, s.x2, options);
    ASSERT_TRUE(r.ok()) << r.error();
    size_t recovered = 0, false_positives = 0;
    for (size_t i = 0; i < s.x1.size(); ++i) {
      recovered += r->inliers[i] && truly_inlier[i];
      // A random point can fall near its epipolar line by chance: count, and bound it.
      false_positives += r->inliers[i] && !truly_inlier[i];
    }
    EXPECT_GE(recovered, size_t(0.95 * 210));
    EXPECT_LE(false_positives, 9u);  // 90 outliers, a 3 px band of a ~700 px line: ~1 %
    EXPECT_LT(r->iterations, options.max_iterations);  // the adaptive count stopped early
    auto again = fundamental_ransac(s.x1, s.x2, options);
    EXPECT_EQ(again->F, r->F);  // seeded: reproducible
  }
}

TEST(Ransac, AllOutliersIsAnError) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 640);
  std::vector<Vec2> a, b;
  for (int i = 0; i < 40; ++i) a.emplace_back(u(rng), u(rng)), b.emplace_back(u(rng), u(rng));
  RansacOptions options;
  options.threshold_px = 1e-6;
  EXPECT_FALSE(fundamental_ransac(a, b, options).ok());
  EXPECT_FALSE(fundamental_ransac(std::vector<Vec2>(3), std::vector<Vec2>(3)).ok());
}

TEST(Epipoles, AreTheImagesOfTheOtherCentre) {
  Scene s = default_scene();
  Mat3 F = *fundamental_from_projections(s.P1(), s.P2());
  auto e = epipoles(F);
  ASSERT_TRUE(e.ok()) << e.error();
  Vec3 c2 = -s.pose.R.transpose() * s.pose.t;
  Vec2 e1 = project(s.P1(), c2), e2 = project(s.P2(), Vec3::Zero());
  EXPECT_LT((e->e1.hnormalized() - e1).norm(), 1e-6);
  EXPECT_LT((e->e2.hnormalized() - e2).norm(), 1e-6);
  EXPECT_FALSE(epipoles(Mat3::Identity()).ok());  // rank 3
}

TEST(Bougnoux, FocalLengthsComeBackFromTheirF) {
  // The check from the thesis's references: principal points (500, 600) and (500, 400),
  // focal lengths 1100 and 900.
  Mat3 K1 = intrinsic_matrix(1100, 1100, 500, 600), K2 = intrinsic_matrix(900, 900, 500, 400);
  Pose pose{rotation_from_vector(Vec3(0.1, -0.3, 0.05)), Vec3(-300, 40, 60)};
  Mat3 F = *fundamental_from_projections(projection_matrix(K1, Pose{}), projection_matrix(K2, pose));
  auto f = bougnoux_focal_lengths(F, Vec2(500, 600), Vec2(500, 400));
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_NEAR(f->f1, 1100, 1e-6);
  EXPECT_NEAR(f->f2, 900, 1e-6);
}

TEST(Bougnoux, PureForwardMotionIsAnError) {
  Mat3 K = intrinsic_matrix(800, 800, 320, 240);
  Mat3 F = *fundamental_from_projections(projection_matrix(K, Pose{}),
                                         projection_matrix(K, {Mat3::Identity(), Vec3(0, 0, -100)}));
  auto f = bougnoux_focal_lengths(F, Vec2(320, 240), Vec2(320, 240));
  EXPECT_FALSE(f.ok());
  EXPECT_NE(f.error().find("Bougnoux"), std::string::npos) << f.error();
}

TEST(Essential, DecompositionReturnsTheSyntheticPoseExactly) {
  Scene s = default_scene();
  Mat3 E = cross_matrix(s.pose.t) * s.pose.R;
  auto candidates = decompose_essential(E);
  ASSERT_TRUE(candidates.ok());
  int exact = 0;
  for (const Pose& p : *candidates)
    exact += (p.R - s.pose.R).norm() < 1e-12 && (p.t - s.pose.t.normalized()).norm() < 1e-12;
  EXPECT_EQ(exact, 1);
  auto chosen = pose_from_essential(E, s.K1, s.K2, s.x1, s.x2);
  ASSERT_TRUE(chosen.ok()) << chosen.error();
  EXPECT_LT((chosen->pose.R - s.pose.R).norm(), 1e-12);
  EXPECT_LT((chosen->pose.t - s.pose.t.normalized()).norm(), 1e-12);
  EXPECT_EQ(chosen->points_in_front, s.x1.size());
  EXPECT_FALSE(decompose_essential(Mat3::Zero()).ok());
  EXPECT_FALSE(essential_from_fundamental(E, Mat3::Zero(), s.K2).ok());  // singular K
}

TEST(Rectification, MakesEpipolarLinesRows) {
  Scene s = default_scene(100);
  auto r = rectify_fusiello(s.P1(), s.P2(), {640, 480});
  ASSERT_TRUE(r.ok()) << r.error();
  double worst = 0;
  for (size_t i = 0; i < s.x1.size(); ++i) {
    Vec2 a = (r->T1 * s.x1[i].homogeneous()).hnormalized();
    Vec2 b = (r->T2 * s.x2[i].homogeneous()).hnormalized();
    worst = std::max(worst, std::abs(a.y() - b.y()));
    // T maps the original camera onto the new one: the rectified pixel is the new camera's.
    EXPECT_LT((a - project(r->P1, s.X[i])).norm(), 1e-7);
  }
  EXPECT_LT(worst, 1e-8);
  // The image centre stays in view, the images upright (x right, y down preserved).
  Vec2 centre = (r->T1 * Vec3(319.5, 239.5, 1)).hnormalized();
  EXPECT_NEAR(centre.x(), 319.5, 1e-6);
  EXPECT_NEAR(centre.y(), 239.5, 20);
  Vec2 right = (r->T1 * Vec3(400, 239.5, 1)).hnormalized();
  EXPECT_GT(right.x(), centre.x());
  EXPECT_LT((r->rectified_to_original1() * r->T1 - Mat3::Identity() * (r->rectified_to_original1() * r->T1)(2, 2)).norm(), 1e-9);
}

TEST(Rectification, DegenerateCamerasAreErrors) {
  Mat3 K = intrinsic_matrix(800, 800, 320, 240);
  Mat34 P = projection_matrix(K, Pose{});
  EXPECT_NE(rectify_fusiello(P, projection_matrix(K, {rotation_from_vector(Vec3(0, 0.1, 0)), Vec3::Zero()}), {640, 480})
                .error().find("same centre"), std::string::npos);
  EXPECT_NE(rectify_fusiello(P, projection_matrix(K, {Mat3::Identity(), Vec3(0, 0, -50)}), {640, 480})
                .error().find("forward motion"), std::string::npos);
  EXPECT_FALSE(rectify_fusiello(P, P, {0, 0}).ok());
}

}  // namespace
