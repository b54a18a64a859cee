#include "hostmath/camera.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

namespace hostmath {

Mat3 intrinsic_matrix(double fx, double fy, double cx, double cy, double skew) {
  Mat3 K;
  K << fx, skew, cx, 0, fy, cy, 0, 0, 1;
  return K;
}

Mat34 projection_matrix(const Mat3& K, const Pose& pose) {
  Mat34 Rt;
  Rt << pose.R, pose.t;
  return K * Rt;
}

namespace {

// Relative singularity test: a 3x3 block whose determinant is tiny against its entries' scale.
bool nearly_singular(const Mat3& M) {
  double scale = M.cwiseAbs().maxCoeff();
  return scale == 0.0 || std::abs(M.determinant()) <= 1e-12 * scale * scale * scale;
}

}  // namespace

Result<CameraDecomposition> decompose_projection(const Mat34& P_in) {
  Mat34 P = P_in;
  Mat3 M = P.leftCols<3>();
  if (!P.allFinite()) return Error{"projection matrix has non-finite entries"};
  if (nearly_singular(M))
    return Error{"projection matrix's left 3x3 block is singular (a camera at infinity)"};
  if (M.determinant() < 0) {  // P is defined up to scale; choose the sign that makes det(R) = +1
    P = -P;
    M = -M;
  }
  // RQ through QR of the row-reversed transpose: with J the exchange matrix,
  // (J M)^T = Q U gives M = (J U^T J)(J Q^T), upper triangular times orthogonal.
  Mat3 J = Mat3::Zero();
  J(0, 2) = J(1, 1) = J(2, 0) = 1;
  Eigen::HouseholderQR<Mat3> qr((J * M).transpose());
  Mat3 U = qr.matrixQR().triangularView<Eigen::Upper>();
  Mat3 Q = qr.householderQ();
  Mat3 K = J * U.transpose() * J;
  Mat3 R = J * Q.transpose();
  // Make K's diagonal positive; D = D^-1 keeps the product.
  Mat3 D = Mat3::Identity();
  for (int i = 0; i < 3; ++i)
    if (K(i, i) < 0) D(i, i) = -1;
  K = K * D;
  R = D * R;
  if (R.determinant() < 0) return Error{"projection matrix decomposes to a reflection"};
  double s = K(2, 2);
  CameraDecomposition out;
  out.K = K / s;
  out.pose.R = R;
  out.pose.t = out.K.inverse() * P.col(3) / s;
  out.centre = -R.transpose() * out.pose.t;
  return out;
}

Result<Vec3> optical_centre(const Mat34& P) {
  Mat3 M = P.leftCols<3>();
  if (!P.allFinite() || nearly_singular(M))
    return Error{"projection matrix's left 3x3 block is singular (a camera at infinity)"};
  return Vec3(-M.inverse() * P.col(3));
}

Result<Mat3> inverse_intrinsics(const Mat3& K) {
  if (!K.allFinite()) return Error{"camera matrix has non-finite entries"};
  if (K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) == 0)
    return Error{"camera matrix is not upper triangular with K(2,2) != 0"};
  if (K(0, 0) == 0 || K(1, 1) == 0 || nearly_singular(K))
    return Error{"camera matrix is singular (a zero focal length)"};
  return Mat3(K.inverse());
}

Vec2 project(const Mat34& P, const Vec3& X) {
  Vec3 x = P * X.homogeneous();
  return x.hnormalized();
}

double depth(const Mat34& P, const Vec3& X) {
  // Hartley & Zisserman 6.2.3: sign(det M) w / (||m3|| T) with T = 1 for a finite point.
  Mat3 M = P.leftCols<3>();
  double w = P.row(2).dot(X.homogeneous());
  double sign = M.determinant() < 0 ? -1.0 : 1.0;
  return sign * w / M.row(2).norm();
}

Result<Vec3> triangulate(const Mat34& P1, const Mat34& P2, const Vec2& x1, const Vec2& x2) {
  auto c1 = optical_centre(P1), c2 = optical_centre(P2);
  if (!c1 || !c2) return Error{!c1 ? c1.error() : c2.error()};
  double baseline = (*c1 - *c2).norm();
  if (baseline <= 1e-12 * std::max(1.0, c1->norm()))
    return Error{"cannot triangulate: the two cameras have the same centre"};
  Eigen::Matrix4d A;
  A.row(0) = x1.x() * P1.row(2) - P1.row(0);
  A.row(1) = x1.y() * P1.row(2) - P1.row(1);
  A.row(2) = x2.x() * P2.row(2) - P2.row(0);
  A.row(3) = x2.y() * P2.row(2) - P2.row(1);
  // Scale rows to unit length so pixel magnitudes do not weight one view over the other.
  for (int i = 0; i < 4; ++i) A.row(i).normalize();
  Eigen::JacobiSVD<Eigen::Matrix4d> svd(A, Eigen::ComputeFullV);
  Vec4 X = svd.matrixV().col(3);
  if (std::abs(X.w()) <= 1e-12 * X.head<3>().norm())
    return Error{"cannot triangulate: the rays are parallel (a point at infinity)"};
  return Vec3(X.hnormalized());
}

Mat3 rotation_from_vector(const Vec3& r) {
  double angle = r.norm();
  if (angle < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

Vec3 vector_from_rotation(const Mat3& R) {
  Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

}  // namespace hostmath
