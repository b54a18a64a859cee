#include "hostmath/rectify.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace hostmath {

namespace {

Mat3 normalized_homography(const Mat3& H) { return H / H(2, 2); }

}  // namespace

Mat3 Rectification::rectified_to_original1() const { return normalized_homography(T1.inverse()); }
Mat3 Rectification::rectified_to_original2() const { return normalized_homography(T2.inverse()); }

Result<Rectification> rectify_fusiello(const Mat34& P1, const Mat34& P2, ImageSize size) {
  if (size.width <= 0 || size.height <= 0) return Error{"rectification needs the image size"};
  auto cam1 = decompose_projection(P1);
  if (!cam1) return Error{"camera 1: " + cam1.error()};
  auto cam2 = decompose_projection(P2);
  if (!cam2) return Error{"camera 2: " + cam2.error()};
  Vec3 baseline = cam2->centre - cam1->centre;
  double scale = std::max({1.0, cam1->centre.norm(), cam2->centre.norm()});
  if (baseline.norm() <= 1e-9 * scale)
    return Error{"the two cameras have the same centre: there is no baseline to rectify along"};
  // New x axis along the baseline. Fusiello writes c1 - c2; with image axes x right, y down and
  // the second camera to the right that turns the images upside down, so the sign is chosen to
  // agree with the first camera's x axis.
  Vec3 v1 = baseline;
  if (v1.dot(cam1->pose.R.row(0).transpose()) < 0) v1 = -v1;
  Vec3 old_z = cam1->pose.R.row(2).transpose();
  Vec3 v2 = old_z.cross(v1);
  if (v2.norm() <= 1e-6 * v1.norm())
    return Error{"the baseline is parallel to the optical axis (pure forward motion): the "
                 "epipoles lie in the image and no pair of homographies rectifies it"};
  Vec3 v3 = v1.cross(v2);
  Rectification out;
  out.R.row(0) = v1.normalized().transpose();
  out.R.row(1) = v2.normalized().transpose();
  out.R.row(2) = v3.normalized().transpose();

  Mat3 A = (cam1->K + cam2->K) / 2;
  A(0, 1) = 0;
  const Mat3 L1 = P1.leftCols<3>(), L2 = P2.leftCols<3>();
  // Shift the principal point so each image centre maps onto the rectified centre.
  Vec2 centre((size.width - 1) / 2.0, (size.height - 1) / 2.0);
  auto centre_shift = [&](const Mat3& L) {
    Vec2 mapped = ((A * out.R) * L.inverse() * centre.homogeneous()).hnormalized();
    return Vec2(centre - mapped);
  };
  Vec2 d1 = centre_shift(L1), d2 = centre_shift(L2);
  double dy = (d1.y() + d2.y()) / 2;
  out.A1 = A;
  out.A1(0, 2) += d1.x();
  out.A1(1, 2) += dy;
  out.A2 = A;
  out.A2(0, 2) += d2.x();
  out.A2(1, 2) += dy;
  Mat34 Rc1, Rc2;
  Rc1 << out.R, -out.R * cam1->centre;
  Rc2 << out.R, -out.R * cam2->centre;
  out.P1 = out.A1 * Rc1;
  out.P2 = out.A2 * Rc2;
  out.T1 = normalized_homography(out.P1.leftCols<3>() * L1.inverse());
  out.T2 = normalized_homography(out.P2.leftCols<3>() * L2.inverse());
  return out;
}

Vec2 rectified_to_raw_pixel(const Mat3& rectified_to_original, const Mat3& K, const Distortion& d,
                            const Vec2& rectified_pixel) {
  Vec2 ideal = (rectified_to_original * rectified_pixel.homogeneous()).hnormalized();
  return distort_pixel(K, d, ideal);
}

Result<Vec2> raw_to_rectified_pixel(const Mat3& T, const Mat3& K, const Distortion& d,
                                    const Vec2& raw_pixel) {
  auto ideal = undistort_pixel(K, d, raw_pixel);
  if (!ideal) return Error{ideal.error()};
  return Vec2((T * ideal->homogeneous()).hnormalized());
}

}  // namespace hostmath
