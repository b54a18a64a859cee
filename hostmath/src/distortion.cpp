#include "hostmath/distortion.h"

#include <Eigen/LU>
#include <cmath>

namespace hostmath {

Vec2 distort_normalized(const Vec2& p, const Distortion& d) {
  double x = p.x(), y = p.y();
  double r2 = x * x + y * y;
  double radial = 1 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  return {x * radial + 2 * d.p1 * x * y + d.p2 * (r2 + 2 * x * x),
          y * radial + d.p1 * (r2 + 2 * y * y) + 2 * d.p2 * x * y};
}

namespace {

Eigen::Matrix2d distortion_jacobian(const Vec2& p, const Distortion& d) {
  double x = p.x(), y = p.y();
  double r2 = x * x + y * y;
  double radial = 1 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  double dradial_dr2 = d.k1 + r2 * (2 * d.k2 + 3 * r2 * d.k3);
  Eigen::Matrix2d J;
  J(0, 0) = radial + 2 * x * x * dradial_dr2 + 2 * d.p1 * y + 6 * d.p2 * x;
  J(0, 1) = 2 * x * y * dradial_dr2 + 2 * d.p1 * x + 2 * d.p2 * y;
  J(1, 0) = 2 * x * y * dradial_dr2 + 2 * d.p1 * x + 2 * d.p2 * y;
  J(1, 1) = radial + 2 * y * y * dradial_dr2 + 6 * d.p1 * y + 2 * d.p2 * x;
  return J;
}

}  // namespace

Result<Vec2> undistort_normalized(const Vec2& xd, const Distortion& d) {
  if (d.is_zero()) return xd;
  // A few fixed-point steps (x += xd - f(x)) for a start, then Newton on f(x) = xd.
  Vec2 x = xd;
  for (int i = 0; i < 5; ++i) {
    Vec2 next = x + (xd - distort_normalized(x, d));
    if (!next.allFinite()) break;
    x = next;
  }
  for (int i = 0; i < 20; ++i) {
    Vec2 residual = distort_normalized(x, d) - xd;
    if (residual.norm() < 1e-14) break;
    Eigen::Matrix2d J = distortion_jacobian(x, d);
    if (std::abs(J.determinant()) < 1e-12) break;
    x -= J.inverse() * residual;
  }
  Vec2 residual = distort_normalized(x, d) - xd;
  if (!x.allFinite() || residual.norm() > 1e-9)
    return Error{"undistortion did not converge (the point lies outside the lens model's "
                 "invertible region)"};
  return x;
}

Vec2 distort_pixel(const Mat3& K, const Distortion& d, const Vec2& ideal_pixel) {
  Vec2 n = (K.inverse() * ideal_pixel.homogeneous()).hnormalized();
  return (K * distort_normalized(n, d).homogeneous()).hnormalized();
}

Result<Vec2> undistort_pixel(const Mat3& K, const Distortion& d, const Vec2& distorted_pixel) {
  Vec2 n = (K.inverse() * distorted_pixel.homogeneous()).hnormalized();
  auto u = undistort_normalized(n, d);
  if (!u) return Error{u.error()};
  return Vec2((K * u->homogeneous()).hnormalized());
}

}  // namespace hostmath
