#include "hostmath/calibration.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "hostmath/epipolar.h"
#include "point_normalization.h"

namespace hostmath {

Vec2 project_point(const Mat3& K, const Distortion& d, const Pose& pose, const Vec3& X) {
  Vec3 c = pose.R * X + pose.t;
  Vec2 n = distort_normalized(c.hnormalized(), d);
  return {K(0, 0) * n.x() + K(0, 1) * n.y() + K(0, 2), K(1, 1) * n.y() + K(1, 2)};
}

Result<Mat3> homography_dlt(const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
  if (from.size() != to.size() || from.size() < 4)
    return Error{"a homography needs at least 4 point pairs"};
  Mat3 Ta = detail::normalizing_similarity(detail::point_spread(from));
  Mat3 Tb = detail::normalizing_similarity(detail::point_spread(to));
  Eigen::MatrixXd A(2 * from.size(), 9);
  for (size_t i = 0; i < from.size(); ++i) {
    Vec3 a = Ta * from[i].homogeneous(), b = Tb * to[i].homogeneous();
    Eigen::Index r = Eigen::Index(2 * i);
    A.row(r) << 0, 0, 0, -b.z() * a.transpose(), b.y() * a.transpose();
    A.row(r + 1) << b.z() * a.transpose(), 0, 0, 0, -b.x() * a.transpose();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  if (!(s(0) > 0) || s(7) <= 1e-9 * s(0))
    return Error{"the points do not determine a homography (collinear or coincident)"};
  Eigen::Matrix<double, 9, 1> h = svd.matrixV().col(8);
  Mat3 H = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(h.data());
  H = Tb.inverse() * H * Ta;
  return Mat3(H / H(2, 2));
}

namespace {

// Eigen's MINPACK port wants a functor type; this one wraps a residual function.
struct Residuals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)> f;
  int n = 0, m = 0;
  int inputs() const { return n; }
  int values() const { return m; }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    f(x, r);
    return 0;
  }
};

// Levenberg-Marquardt with a forward-difference Jacobian; returns false when it diverged.
bool minimize(const Residuals& residuals, Eigen::VectorXd& x) {
  Eigen::NumericalDiff<Residuals> numeric(residuals);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Residuals>> lm(numeric);
  lm.parameters.maxfev = 200 * (residuals.n + 1);
  lm.parameters.xtol = 1e-12;
  lm.parameters.ftol = 1e-12;
  lm.minimize(x);
  return x.allFinite();
}

constexpr int kIntrinsics = 9;  // fx fy cx cy k1 k2 p1 p2 k3

void unpack_intrinsics(const Eigen::VectorXd& x, Mat3& K, Distortion& d, Eigen::Index at = 0) {
  K = intrinsic_matrix(x(at), x(at + 1), x(at + 2), x(at + 3));
  d = {x(at + 4), x(at + 5), x(at + 6), x(at + 7), x(at + 8)};
}

void pack_intrinsics(Eigen::VectorXd& x, Eigen::Index at, const Mat3& K, const Distortion& d) {
  x.segment<kIntrinsics>(at) << K(0, 0), K(1, 1), K(0, 2), K(1, 2), d.k1, d.k2, d.p1, d.p2, d.k3;
}

Pose unpack_pose(const Eigen::VectorXd& x, Eigen::Index at) {
  return {rotation_from_vector(x.segment<3>(at)), x.segment<3>(at + 3)};
}

void pack_pose(Eigen::VectorXd& x, Eigen::Index at, const Pose& p) {
  x.segment<3>(at) = vector_from_rotation(p.R);
  x.segment<3>(at + 3) = p.t;
}

// The second camera's board pose from the first's and the rig: X2 = R (R1 X + t1) + T.
Pose second_camera_pose(const Pose& rig, const Pose& first) {
  return {rig.R * first.R, rig.R * first.t + rig.t};
}

void add_residuals(const Mat3& K, const Distortion& d, const Pose& pose,
                   const std::vector<Vec3>& object, const std::vector<Vec2>& pixels,
                   Eigen::VectorXd& r, Eigen::Index& at) {
  for (size_t i = 0; i < object.size(); ++i) {
    Vec2 e = project_point(K, d, pose, object[i]) - pixels[i];
    r(at++) = e.x();
    r(at++) = e.y();
  }
}

// Zhang's closed form on homographies of pixels preconditioned by N (so B's entries have
// comparable sizes); returns N K.
Result<Mat3> zhang_intrinsics(const std::vector<Mat3>& H) {
  auto v = [](const Mat3& h, int i, int j) {
    Eigen::Matrix<double, 6, 1> out;
    out << h(0, i) * h(0, j), h(0, i) * h(1, j) + h(1, i) * h(0, j), h(1, i) * h(1, j),
        h(2, i) * h(0, j) + h(0, i) * h(2, j), h(2, i) * h(1, j) + h(1, i) * h(2, j),
        h(2, i) * h(2, j);
    return out;
  };
  Eigen::MatrixXd V(2 * H.size() + 1, 6);
  for (size_t k = 0; k < H.size(); ++k) {
    Mat3 h = H[k] / H[k].col(0).norm();
    V.row(Eigen::Index(2 * k)) = v(h, 0, 1).transpose();
    V.row(Eigen::Index(2 * k + 1)) = (v(h, 0, 0) - v(h, 1, 1)).transpose();
  }
  V.row(V.rows() - 1) << 0, 1, 0, 0, 0, 0;  // zero skew
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(V, Eigen::ComputeFullV);
  Eigen::Matrix<double, 6, 1> b = svd.matrixV().col(5);
  if (b(0) < 0) b = -b;
  double B11 = b(0), B12 = b(1), B22 = b(2), B13 = b(3), B23 = b(4), B33 = b(5);
  double den = B11 * B22 - B12 * B12;
  if (!(B11 > 0) || !(den > 0)) return Error{"Zhang's closed form: B is not positive definite"};
  double v0 = (B12 * B13 - B11 * B23) / den;
  double lambda = B33 - (B13 * B13 + v0 * (B12 * B13 - B11 * B23)) / B11;
  if (!(lambda / B11 > 0)) return Error{"Zhang's closed form: no real focal length"};
  double alpha = std::sqrt(lambda / B11);
  double beta = std::sqrt(lambda * B11 / den);
  double u0 = -B13 * alpha * alpha / lambda;
  return intrinsic_matrix(alpha, beta, u0, v0);
}

// The fallback OpenCV uses: principal point at the image centre (the origin after N), solve
// only for the two focal lengths.
Result<Mat3> focal_lengths_only(const std::vector<Mat3>& H) {
  Eigen::MatrixXd A(2 * H.size(), 2);
  Eigen::VectorXd y(2 * H.size());
  for (size_t k = 0; k < H.size(); ++k) {
    Mat3 h = H[k] / H[k].col(0).norm();
    Eigen::Index r = Eigen::Index(2 * k);
    A.row(r) << h(0, 0) * h(0, 1), h(1, 0) * h(1, 1);
    y(r) = -h(2, 0) * h(2, 1);
    A.row(r + 1) << h(0, 0) * h(0, 0) - h(0, 1) * h(0, 1), h(1, 0) * h(1, 0) - h(1, 1) * h(1, 1);
    y(r + 1) = -(h(2, 0) * h(2, 0) - h(2, 1) * h(2, 1));
  }
  Eigen::Vector2d ab = A.colPivHouseholderQr().solve(y);
  if (!(ab(0) > 0) || !(ab(1) > 0)) return Error{"the views do not determine the focal length"};
  return intrinsic_matrix(1 / std::sqrt(ab(0)), 1 / std::sqrt(ab(1)), 0, 0);
}

Pose pose_from_homography(const Mat3& K, const Mat3& H) {
  Mat3 Ki = K.inverse();
  Vec3 h1 = Ki * H.col(0), h2 = Ki * H.col(1), h3 = Ki * H.col(2);
  double lambda = 1 / h1.norm();
  if ((lambda * h3).z() < 0) lambda = -lambda;  // the board is in front of the camera
  Vec3 r1 = lambda * h1, r2 = lambda * h2, r3 = r1.cross(r2);
  Mat3 R;
  R << r1, r2, r3;
  Eigen::JacobiSVD<Mat3> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) R = -R;
  return {R, lambda * h3};
}

}  // namespace

Result<CameraCalibration> calibrate_camera(const std::vector<Vec3>& object,
                                           const std::vector<std::vector<Vec2>>& views,
                                           ImageSize size) {
  if (views.size() < 3)
    return Error{"calibration needs at least 3 views of the target, got " +
                 std::to_string(views.size())};
  if (object.size() < 4) return Error{"the calibration target needs at least 4 points"};
  if (size.width <= 0 || size.height <= 0) return Error{"calibration needs the image size"};
  for (const Vec3& p : object)
    if (p.z() != 0) return Error{"the calibration target must be planar (z = 0)"};
  std::vector<Vec2> plane;
  for (const Vec3& p : object) plane.push_back(p.head<2>());
  // Precondition pixels: centre and scale by the image size.
  double s = std::max(size.width, size.height);
  Mat3 N;
  N << 1 / s, 0, -(size.width - 1) / (2 * s), 0, 1 / s, -(size.height - 1) / (2 * s), 0, 0, 1;
  std::vector<Mat3> H;
  for (size_t v = 0; v < views.size(); ++v) {
    if (views[v].size() != object.size())
      return Error{"view " + std::to_string(v + 1) + " has " + std::to_string(views[v].size()) +
                   " points, the target " + std::to_string(object.size())};
    auto h = homography_dlt(plane, views[v]);
    if (!h) return Error{"view " + std::to_string(v + 1) + ": " + h.error()};
    H.push_back(N * *h);
  }
  auto Kn = zhang_intrinsics(H);
  if (!Kn || (*Kn)(0, 2) < -0.5 || (*Kn)(0, 2) > 0.5 || (*Kn)(1, 2) < -0.5 || (*Kn)(1, 2) > 0.5)
    Kn = focal_lengths_only(H);  // Zhang's estimate is unusable (near-parallel views)
  if (!Kn) return Error{"calibration: " + Kn.error()};
  Mat3 K = N.inverse() * *Kn;
  K(0, 1) = 0;

  const Eigen::Index nv = Eigen::Index(views.size());
  Eigen::VectorXd x(kIntrinsics + 6 * nv);
  x.head<kIntrinsics>() << K(0, 0), K(1, 1), K(0, 2), K(1, 2), 0, 0, 0, 0, 0;
  for (Eigen::Index v = 0; v < nv; ++v)
    pack_pose(x, kIntrinsics + 6 * v, pose_from_homography(K, N.inverse() * H[size_t(v)]));
  Residuals r;
  r.n = int(x.size());
  r.m = int(2 * object.size() * views.size());
  r.f = [&](const Eigen::VectorXd& p, Eigen::VectorXd& out) {
    Mat3 k;
    Distortion d;
    unpack_intrinsics(p, k, d);
    Eigen::Index at = 0;
    for (Eigen::Index v = 0; v < nv; ++v)
      add_residuals(k, d, unpack_pose(p, kIntrinsics + 6 * v), object, views[size_t(v)], out, at);
  };
  if (!minimize(r, x)) return Error{"calibration diverged"};
  CameraCalibration out;
  out.size = size;
  unpack_intrinsics(x, out.K, out.distortion);
  if (!(out.K(0, 0) > 0) || !(out.K(1, 1) > 0)) return Error{"calibration converged to f <= 0"};
  for (Eigen::Index v = 0; v < nv; ++v) out.views.push_back(unpack_pose(x, kIntrinsics + 6 * v));
  out.rms = reprojection_rms(out, object, views);
  return out;
}

double reprojection_rms(const CameraCalibration& camera, const std::vector<Vec3>& object,
                        const std::vector<std::vector<Vec2>>& views) {
  double sum = 0;
  size_t count = 0;
  for (size_t v = 0; v < views.size() && v < camera.views.size(); ++v)
    for (size_t i = 0; i < object.size(); ++i, ++count)
      sum += (project_point(camera.K, camera.distortion, camera.views[v], object[i]) -
              views[v][i]).squaredNorm();
  return count ? std::sqrt(sum / double(count)) : 0.0;
}

Result<StereoCalibration> calibrate_stereo(const std::vector<Vec3>& object,
                                           const std::vector<std::vector<Vec2>>& views1,
                                           const std::vector<std::vector<Vec2>>& views2,
                                           ImageSize size) {
  if (views1.size() != views2.size())
    return Error{"stereo calibration needs the same views in both cameras (" +
                 std::to_string(views1.size()) + " and " + std::to_string(views2.size()) + ")"};
  auto c1 = calibrate_camera(object, views1, size);
  if (!c1) return Error{"camera 1: " + c1.error()};
  auto c2 = calibrate_camera(object, views2, size);
  if (!c2) return Error{"camera 2: " + c2.error()};
  // Start from the per-view relative poses' component-wise median (robust to one bad view).
  const size_t nv = views1.size();
  std::vector<double> comps[6];
  for (size_t v = 0; v < nv; ++v) {
    Mat3 R = c2->views[v].R * c1->views[v].R.transpose();
    Vec3 t = c2->views[v].t - R * c1->views[v].t;
    Vec3 rv = vector_from_rotation(R);
    for (int k = 0; k < 3; ++k) comps[k].push_back(rv(k)), comps[k + 3].push_back(t(k));
  }
  Eigen::VectorXd x(6 + 6 * Eigen::Index(nv));
  for (int k = 0; k < 6; ++k) {
    std::nth_element(comps[k].begin(), comps[k].begin() + long(nv / 2), comps[k].end());
    x(k) = comps[k][nv / 2];
  }
  for (size_t v = 0; v < nv; ++v) pack_pose(x, 6 + 6 * Eigen::Index(v), c1->views[v]);
  Residuals r;
  r.n = int(x.size());
  r.m = int(4 * object.size() * nv);
  r.f = [&](const Eigen::VectorXd& p, Eigen::VectorXd& out) {
    Pose rel = unpack_pose(p, 0);
    Eigen::Index at = 0;
    for (size_t v = 0; v < nv; ++v) {
      Pose p1 = unpack_pose(p, 6 + 6 * Eigen::Index(v));
      add_residuals(c1->K, c1->distortion, p1, object, views1[v], out, at);
      add_residuals(c2->K, c2->distortion, second_camera_pose(rel, p1), object, views2[v], out, at);
    }
  };
  if (!minimize(r, x)) return Error{"stereo calibration diverged"};

  // Then everything at once (OpenCV's stereoCalibrate without CALIB_FIX_INTRINSIC): both
  // cameras' intrinsics and lenses move with the rig and the board poses, so each camera's
  // intrinsics also answer to the other camera's view of the same boards.
  constexpr Eigen::Index kFirst = 6, kSecond = 6 + kIntrinsics, kPoses = 6 + 2 * kIntrinsics;
  Eigen::VectorXd y(kPoses + 6 * Eigen::Index(nv));
  y.head<6>() = x.head<6>();
  pack_intrinsics(y, kFirst, c1->K, c1->distortion);
  pack_intrinsics(y, kSecond, c2->K, c2->distortion);
  y.tail(6 * Eigen::Index(nv)) = x.tail(6 * Eigen::Index(nv));
  Residuals joint;
  joint.n = int(y.size());
  joint.m = r.m;
  joint.f = [&](const Eigen::VectorXd& p, Eigen::VectorXd& out) {
    Mat3 K1, K2;
    Distortion d1, d2;
    unpack_intrinsics(p, K1, d1, kFirst);
    unpack_intrinsics(p, K2, d2, kSecond);
    Pose rel = unpack_pose(p, 0);
    Eigen::Index at = 0;
    for (size_t v = 0; v < nv; ++v) {
      Pose p1 = unpack_pose(p, kPoses + 6 * Eigen::Index(v));
      add_residuals(K1, d1, p1, object, views1[v], out, at);
      add_residuals(K2, d2, second_camera_pose(rel, p1), object, views2[v], out, at);
    }
  };
  if (!minimize(joint, y)) return Error{"stereo calibration diverged"};
  StereoCalibration out;
  out.first = *c1;
  out.second = *c2;
  unpack_intrinsics(y, out.first.K, out.first.distortion, kFirst);
  unpack_intrinsics(y, out.second.K, out.second.distortion, kSecond);
  if (!(out.first.K(0, 0) > 0) || !(out.first.K(1, 1) > 0) || !(out.second.K(0, 0) > 0) ||
      !(out.second.K(1, 1) > 0))
    return Error{"stereo calibration converged to f <= 0"};
  out.relative = unpack_pose(y, 0);
  for (size_t v = 0; v < nv; ++v) {
    out.first.views[v] = unpack_pose(y, kPoses + 6 * Eigen::Index(v));
    out.second.views[v] = second_camera_pose(out.relative, out.first.views[v]);
  }
  // Both cameras see every corner, so the joint RMS is the quadratic mean of the two.
  out.first.rms = reprojection_rms(out.first, object, views1);
  out.second.rms = reprojection_rms(out.second, object, views2);
  out.rms = std::sqrt((out.first.rms * out.first.rms + out.second.rms * out.second.rms) / 2);
  if (out.relative.t.norm() <= 0) return Error{"the two cameras have the same centre"};
  out.E = essential_from_pose(out.relative);
  auto F = fundamental_from_essential(out.E, out.first.K, out.second.K);
  if (!F) return Error{F.error()};
  out.F = *F;
  return out;
}

StereoCalibration scale_calibration(const StereoCalibration& stereo, ImageSize size) {
  StereoCalibration out = stereo;
  const double sx = double(size.width) / stereo.first.size.width;
  const double sy = double(size.height) / stereo.first.size.height;
  Mat3 S;
  S << sx, 0, 0.5 * sx - 0.5, 0, sy, 0.5 * sy - 0.5, 0, 0, 1;
  for (CameraCalibration* c : {&out.first, &out.second}) {
    c->K = S * c->K;
    c->size = size;
    c->rms *= (sx + sy) / 2;
  }
  out.rms *= (sx + sy) / 2;
  auto F = fundamental_from_essential(out.E, out.first.K, out.second.K);
  if (F) out.F = *F;
  return out;
}

Result<Rectification> rectify_calibrated(const StereoCalibration& stereo) {
  return rectify_fusiello(projection_matrix(stereo.first.K, Pose{}),
                          projection_matrix(stereo.second.K, stereo.relative), stereo.first.size);
}

}  // namespace hostmath
