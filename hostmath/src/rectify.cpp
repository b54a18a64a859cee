#include "hostmath/rectify.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <limits>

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

namespace {

// Where a camera's raw image lands in the rectified view: the outer (bounding) and inner
// (inscribed, axis-aligned) rectangles of its traced border.
struct Footprint {
  double outer_x0, outer_x1, outer_y0, outer_y1;
  double inner_x0, inner_x1, inner_y0, inner_y1;
};

Result<Footprint> footprint(const Mat3& T, const Mat3& K, const Distortion& d, ImageSize size) {
  constexpr int kSteps = 64;
  const double inf = std::numeric_limits<double>::infinity();
  Footprint f{inf, -inf, inf, -inf, -inf, inf, -inf, inf};
  const double w = size.width - 1, h = size.height - 1;
  for (int i = 0; i <= kSteps; ++i) {
    double t = double(i) / kSteps;
    // left, right, top, bottom edge points of the raw image (pixel centres)
    const Vec2 edge[4] = {{0, t * h}, {w, t * h}, {t * w, 0}, {t * w, h}};
    for (int e = 0; e < 4; ++e) {
      auto p = raw_to_rectified_pixel(T, K, d, edge[e]);
      if (!p) return Error{"the raw image's border does not undistort: " + p.error()};
      f.outer_x0 = std::min(f.outer_x0, p->x()), f.outer_x1 = std::max(f.outer_x1, p->x());
      f.outer_y0 = std::min(f.outer_y0, p->y()), f.outer_y1 = std::max(f.outer_y1, p->y());
      if (e == 0) f.inner_x0 = std::max(f.inner_x0, p->x());
      if (e == 1) f.inner_x1 = std::min(f.inner_x1, p->x());
      if (e == 2) f.inner_y0 = std::max(f.inner_y0, p->y());
      if (e == 3) f.inner_y1 = std::min(f.inner_y1, p->y());
    }
  }
  return f;
}

}  // namespace

Result<Rectification> fit_rectified_view(const Rectification& r, const Mat3& K1, const Distortion& d1,
                                         const Mat3& K2, const Distortion& d2, ImageSize size,
                                         double alpha) {
  if (!(alpha >= 0 && alpha <= 1)) return Error{"alpha must lie in 0..1"};
  auto f1 = footprint(r.T1, K1, d1, size);
  if (!f1) return Error{"camera 1: " + f1.error()};
  auto f2 = footprint(r.T2, K2, d2, size);
  if (!f2) return Error{"camera 2: " + f2.error()};
  // Rows are shared: the inner vertical range is both cameras' intersection, the outer their
  // union. Horizontally each camera has its own.
  double in_y0 = std::max(f1->inner_y0, f2->inner_y0), in_y1 = std::min(f1->inner_y1, f2->inner_y1);
  double out_y0 = std::min(f1->outer_y0, f2->outer_y0), out_y1 = std::max(f1->outer_y1, f2->outer_y1);
  double in_w = std::min(f1->inner_x1 - f1->inner_x0, f2->inner_x1 - f2->inner_x0);
  double out_w = std::max(f1->outer_x1 - f1->outer_x0, f2->outer_x1 - f2->outer_x0);
  if (!(in_w > 0) || !(in_y1 > in_y0)) return Error{"the rectified views share no valid region"};
  // Pixel centres span W - 1 by H - 1 pixels.
  const double W = size.width - 1, H = size.height - 1;
  double s0 = std::max(W / in_w, H / (in_y1 - in_y0));      // alpha 0: the inner region fills
  double s1 = std::min(W / out_w, H / (out_y1 - out_y0));   // alpha 1: the outer region fits
  double s = s0 * (1 - alpha) + s1 * alpha;
  double cy = ((in_y0 + in_y1) * (1 - alpha) + (out_y0 + out_y1) * alpha) / 2;
  auto view = [&](const Footprint& f) {
    double cx = ((f.inner_x0 + f.inner_x1) * (1 - alpha) + (f.outer_x0 + f.outer_x1) * alpha) / 2;
    Mat3 S;
    S << s, 0, W / 2 - s * cx, 0, s, H / 2 - s * cy, 0, 0, 1;
    return S;
  };
  Mat3 S1 = view(*f1), S2 = view(*f2);
  Rectification out = r;
  out.A1 = S1 * r.A1, out.A2 = S2 * r.A2;
  out.P1 = S1 * r.P1, out.P2 = S2 * r.P2;
  out.T1 = normalized_homography(S1 * r.T1), out.T2 = normalized_homography(S2 * r.T2);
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
