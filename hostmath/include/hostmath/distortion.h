// Lens distortion in OpenCV's model and coefficient order (k1, k2, p1, p2, k3), applied in
// normalized camera coordinates (x = (u - cx) / fx, ...). The thesis's radial model (chapter 6)
// is the p1 = p2 = 0 case.
#pragma once

#include "hostmath/camera.h"

namespace hostmath {

struct Distortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool is_zero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
};

// Ideal normalized point -> where the lens puts it.
Vec2 distort_normalized(const Vec2& x, const Distortion& d);
// The inverse, by fixed-point iteration (as OpenCV's undistortPoints) refined by Newton steps;
// fails when the iteration does not converge (a point outside the model's invertible region).
Result<Vec2> undistort_normalized(const Vec2& xd, const Distortion& d);

// The same on pixels of a camera K (K's skew is honoured).
Vec2 distort_pixel(const Mat3& K, const Distortion& d, const Vec2& ideal_pixel);
Result<Vec2> undistort_pixel(const Mat3& K, const Distortion& d, const Vec2& distorted_pixel);

}  // namespace hostmath
