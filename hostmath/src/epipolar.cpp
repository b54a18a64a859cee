#include "hostmath/epipolar.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include "point_normalization.h"

namespace hostmath {

Mat3 cross_matrix(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

namespace {

Mat3 unit_norm(Mat3 F) {
  double n = F.norm();
  if (n > 0) F /= n;
  // Fix the overall sign so equal matrices compare equal: the largest entry is positive.
  Eigen::Index r, c;
  F.cwiseAbs().maxCoeff(&r, &c);
  return F(r, c) < 0 ? Mat3(-F) : F;
}

// Hartley's normalization: centroid to the origin, mean distance sqrt(2). Fails when the points
// coincide or lie on one line (then no 2D similarity spreads them and F is not determined).
Result<Mat3> normalizing_transform(const std::vector<Vec2>& x, const char* which) {
  detail::PointSpread s = detail::point_spread(x);
  if (!std::isfinite(s.mean_distance))
    return Error{std::string("the points in ") + which + " are not finite"};
  if (s.mean_distance <= 1e-9 * std::max(1.0, s.centroid.norm()))
    return Error{std::string("the points in ") + which + " coincide"};
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(s.covariance);
  if (eig.eigenvalues()(0) <= 1e-10 * eig.eigenvalues()(1))
    return Error{std::string("the points in ") + which + " are collinear"};
  return detail::normalizing_similarity(s);
}

}  // namespace

Result<Mat3> fundamental_eight_point(const std::vector<Vec2>& x1, const std::vector<Vec2>& x2) {
  if (x1.size() != x2.size())
    return Error{"the two point lists differ in length (" + std::to_string(x1.size()) + " and " +
                 std::to_string(x2.size()) + ")"};
  if (x1.size() < 8)
    return Error{"the eight-point algorithm needs at least 8 correspondences, got " +
                 std::to_string(x1.size())};
  auto T1 = normalizing_transform(x1, "image 1");
  if (!T1) return Error{T1.error()};
  auto T2 = normalizing_transform(x2, "image 2");
  if (!T2) return Error{T2.error()};
  Eigen::MatrixXd A(std::max<size_t>(x1.size(), 9), 9);
  A.setZero();
  for (size_t i = 0; i < x1.size(); ++i) {
    Vec3 a = *T1 * x1[i].homogeneous(), b = *T2 * x2[i].homogeneous();
    // x2^T F x1 = sum_ij b_i F_ij a_j, F row-major in the 9-vector.
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) A(Eigen::Index(i), r * 3 + c) = b(r) * a(c);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  // A null space of more than one dimension leaves F undetermined (a homography relates the
  // views: the same centre, or all points on one plane).
  if (s(7) <= 1e-9 * s(0))
    return Error{"the correspondences do not determine F (the eight-point system has rank < 8: "
                 "the cameras share a centre or the points are related by a homography)"};
  Eigen::Matrix<double, 9, 1> f = svd.matrixV().col(8);
  Mat3 F = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(f.data());
  Eigen::JacobiSVD<Mat3> fsvd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Vec3 sv = fsvd.singularValues();
  sv(2) = 0;
  F = fsvd.matrixU() * sv.asDiagonal() * fsvd.matrixV().transpose();
  return unit_norm(T2->transpose() * F * *T1);
}

double sampson_error(const Mat3& F, const Vec2& x1, const Vec2& x2) {
  Vec3 a = x1.homogeneous(), b = x2.homogeneous();
  Vec3 Fa = F * a, Ftb = F.transpose() * b;
  double e = b.dot(Fa);
  double denom = Fa.head<2>().squaredNorm() + Ftb.head<2>().squaredNorm();
  return denom > 0 ? e * e / denom : 0.0;
}

double epipolar_line_distance(const Mat3& F, const Vec2& x1, const Vec2& x2) {
  Vec3 line = F * x1.homogeneous();
  double n = line.head<2>().norm();
  return n > 0 ? std::abs(line.dot(x2.homogeneous())) / n : 0.0;
}

double symmetric_epipolar_error(const Mat3& F, const Vec2& x1, const Vec2& x2) {
  double d2 = epipolar_line_distance(F, x1, x2);
  double d1 = epipolar_line_distance(F.transpose(), x2, x1);
  return 0.5 * (d1 * d1 + d2 * d2);
}

double mean_epipolar_distance(const Mat3& F, const std::vector<Vec2>& x1,
                              const std::vector<Vec2>& x2) {
  if (x1.empty()) return 0.0;
  double sum = 0;
  for (size_t i = 0; i < x1.size(); ++i)
    sum += epipolar_line_distance(F, x1[i], x2[i]) +
           epipolar_line_distance(F.transpose(), x2[i], x1[i]);
  return sum / double(2 * x1.size());
}

namespace {

double epipolar_error(EpipolarMetric metric, const Mat3& F, const Vec2& a, const Vec2& b) {
  return metric == EpipolarMetric::Sampson ? sampson_error(F, a, b)
                                           : symmetric_epipolar_error(F, a, b);
}

size_t mark_inliers(const Mat3& F, const std::vector<Vec2>& x1, const std::vector<Vec2>& x2,
                    const RansacOptions& o, std::vector<bool>& inliers) {
  double t2 = o.threshold_px * o.threshold_px;
  inliers.assign(x1.size(), false);
  size_t count = 0;
  for (size_t i = 0; i < x1.size(); ++i)
    if (epipolar_error(o.metric, F, x1[i], x2[i]) < t2) inliers[i] = true, ++count;
  return count;
}

}  // namespace

Result<RansacResult> fundamental_ransac(const std::vector<Vec2>& x1, const std::vector<Vec2>& x2,
                                        const RansacOptions& options) {
  if (x1.size() != x2.size() || x1.size() < 8)
    return Error{fundamental_eight_point(x1, x2).error()};  // says which of the two it is
  if (!(options.threshold_px > 0) || !(options.confidence > 0 && options.confidence < 1))
    return Error{"RANSAC needs a positive threshold and a confidence in (0, 1)"};
  std::mt19937_64 rng(options.seed);
  const size_t n = x1.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  RansacResult best;
  std::vector<bool> inliers;
  std::vector<Vec2> s1(8), s2(8);
  double needed = options.max_iterations;
  int iteration = 0;
  for (; iteration < options.max_iterations && iteration < needed; ++iteration) {
    // Eight distinct indices: a partial Fisher-Yates shuffle.
    for (size_t k = 0; k < 8; ++k) {
      std::uniform_int_distribution<size_t> pick(k, n - 1);
      std::swap(order[k], order[pick(rng)]);
      s1[k] = x1[order[k]];
      s2[k] = x2[order[k]];
    }
    auto F = fundamental_eight_point(s1, s2);
    if (!F) continue;  // a degenerate sample: draw another
    size_t count = mark_inliers(*F, x1, x2, options, inliers);
    if (count > best.inlier_count) {
      best.F = *F;
      best.inliers = inliers;
      best.inlier_count = count;
      double w = double(count) / double(n);
      double p_good = std::pow(w, 8);
      needed = p_good >= 1.0 ? 0.0
                             : std::log(1 - options.confidence) / std::log1p(-p_good);
    }
  }
  best.iterations = iteration;
  if (best.inlier_count < 8)
    return Error{"RANSAC found no fundamental matrix with at least 8 inliers (" +
                 std::to_string(best.inlier_count) + " at best)"};
  // Refit on the inliers until the set is stable (a few rounds at most).
  for (int round = 0; round < 5; ++round) {
    std::vector<Vec2> i1, i2;
    for (size_t i = 0; i < n; ++i)
      if (best.inliers[i]) i1.push_back(x1[i]), i2.push_back(x2[i]);
    auto F = fundamental_eight_point(i1, i2);
    if (!F) break;
    size_t count = mark_inliers(*F, x1, x2, options, inliers);
    if (count < best.inlier_count) break;
    bool same = inliers == best.inliers;
    best.F = *F;
    best.inliers = inliers;
    best.inlier_count = count;
    if (same) break;
  }
  return best;
}

Result<Epipoles> epipoles(const Mat3& F) {
  Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Vec3 s = svd.singularValues();
  if (!(s(0) > 0) || !F.allFinite()) return Error{"F is zero or not finite"};
  if (s(1) <= 1e-12 * s(0)) return Error{"F has rank 1; the epipoles are not determined"};
  if (s(2) > 1e-6 * s(0)) return Error{"F has rank 3 (not a fundamental matrix)"};
  return Epipoles{svd.matrixV().col(2), svd.matrixU().col(2)};
}

Result<FocalLengths> bougnoux_focal_lengths(const Mat3& F, const Vec2& principal_point1,
                                            const Vec2& principal_point2) {
  auto e = epipoles(F);
  if (!e) return Error{e.error()};
  const Mat3 I = Vec3(1, 1, 0).asDiagonal();
  const Vec3 p1 = principal_point1.homogeneous(), p2 = principal_point2.homogeneous();
  // f1^2 = -(p2^T [e2]x I F p1)(p1^T F^T p2) / (p2^T [e2]x I F I F^T p2), and symmetrically
  // for f2 with F^T and e1 (Hartley & Zisserman, 2nd ed., eq. 19.9 after Bougnoux).
  auto squared_focal = [&I](const Mat3& G, const Vec3& e_other, const Vec3& p, const Vec3& q) {
    Mat3 ex = cross_matrix(e_other);
    double num = -(q.transpose() * ex * I * G * p).value() * (p.transpose() * G.transpose() * q).value();
    double den = (q.transpose() * ex * I * G * I * G.transpose() * q).value();
    return std::pair<double, double>(num, den);
  };
  auto [n1, d1] = squared_focal(F, e->e2, p1, p2);
  auto [n2, d2] = squared_focal(F.transpose(), e->e1, p2, p1);
  double scale = F.norm();
  auto solve = [scale](double num, double den, const char* which) -> Result<double> {
    // num scales with |F|^2 |p|^4 and den with |F|^2 |p|^2: compare den against that size.
    if (std::abs(den) <= 1e-12 * scale * scale || !std::isfinite(num / den))
      return Error{std::string("Bougnoux's formula is singular for ") + which +
                   " (the optical axes meet, e.g. pure forward motion)"};
    double f2 = num / den;
    if (f2 <= 0)
      return Error{std::string("Bougnoux's formula gives no real focal length for ") + which +
                   " (f^2 = " + std::to_string(f2) + ")"};
    return std::sqrt(f2);
  };
  auto f1 = solve(n1, d1, "camera 1");
  if (!f1) return Error{f1.error()};
  auto f2 = solve(n2, d2, "camera 2");
  if (!f2) return Error{f2.error()};
  return FocalLengths{*f1, *f2};
}

Result<Mat3> essential_from_fundamental(const Mat3& F, const Mat3& K1, const Mat3& K2) {
  auto i1 = inverse_intrinsics(K1), i2 = inverse_intrinsics(K2);
  if (!i1 || !i2) return Error{!i1 ? i1.error() : i2.error()};
  return unit_norm(K2.transpose() * F * K1);
}

Mat3 essential_from_pose(const Pose& pose) { return cross_matrix(pose.t) * pose.R; }

Result<Mat3> fundamental_from_essential(const Mat3& E, const Mat3& K1, const Mat3& K2) {
  auto i1 = inverse_intrinsics(K1), i2 = inverse_intrinsics(K2);
  if (!i1 || !i2) return Error{!i1 ? i1.error() : i2.error()};
  return unit_norm(i2->transpose() * E * *i1);
}

Result<Mat3> fundamental_from_projections(const Mat34& P1, const Mat34& P2) {
  auto c1 = optical_centre(P1);
  if (!c1) return Error{c1.error()};
  auto c2 = optical_centre(P2);
  if (!c2) return Error{c2.error()};
  if ((*c1 - *c2).norm() <= 1e-12 * std::max(1.0, c1->norm()))
    return Error{"the two cameras have the same centre; F is undefined"};
  Vec3 e2 = P2 * c1->homogeneous();
  Eigen::Matrix<double, 4, 3> pinv = P1.transpose() * (P1 * P1.transpose()).inverse();
  return unit_norm(cross_matrix(e2) * P2 * pinv);
}

Result<std::array<Pose, 4>> decompose_essential(const Mat3& E) {
  Eigen::JacobiSVD<Mat3> svd(E, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Vec3 s = svd.singularValues();
  if (!E.allFinite() || !(s(0) > 0) || s(1) <= 1e-9 * s(0))
    return Error{"E needs two non-zero singular values to factor into a rotation and a translation"};
  Mat3 U = svd.matrixU(), V = svd.matrixV();
  if (U.determinant() < 0) U = -U;
  if (V.determinant() < 0) V = -V;
  Mat3 W;
  W << 0, 1, 0, -1, 0, 0, 0, 0, 1;  // OpenCV's decomposeEssentialMat's W
  Mat3 R1 = U * W * V.transpose(), R2 = U * W.transpose() * V.transpose();
  Vec3 t = U.col(2);
  return std::array<Pose, 4>{Pose{R1, t}, Pose{R1, -t}, Pose{R2, t}, Pose{R2, -t}};
}

Result<PoseChoice> pose_from_essential(const Mat3& E, const Mat3& K1, const Mat3& K2,
                                       const std::vector<Vec2>& x1, const std::vector<Vec2>& x2) {
  if (x1.size() != x2.size() || x1.empty())
    return Error{"the cheirality test needs matching, non-empty point lists"};
  auto candidates = decompose_essential(E);
  if (!candidates) return Error{candidates.error()};
  auto i1 = inverse_intrinsics(K1), i2 = inverse_intrinsics(K2);
  if (!i1 || !i2) return Error{!i1 ? i1.error() : i2.error()};
  Mat34 P1 = projection_matrix(K1, Pose{});
  std::array<size_t, 4> in_front{};
  for (int c = 0; c < 4; ++c) {
    Mat34 P2 = projection_matrix(K2, (*candidates)[c]);
    for (size_t i = 0; i < x1.size(); ++i) {
      auto X = triangulate(P1, P2, x1[i], x2[i]);
      if (X && depth(P1, *X) > 0 && depth(P2, *X) > 0) ++in_front[c];
    }
  }
  int best = int(std::max_element(in_front.begin(), in_front.end()) - in_front.begin());
  size_t runner_up = 0;
  for (int c = 0; c < 4; ++c)
    if (c != best) runner_up = std::max(runner_up, in_front[c]);
  if (in_front[best] == 0 || in_front[best] <= runner_up)
    return Error{"no (R, t) candidate puts a clear majority of the points in front of both "
                 "cameras"};
  return PoseChoice{(*candidates)[best], in_front[best]};
}

}  // namespace hostmath
