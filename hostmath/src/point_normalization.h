// Hartley's normalization (Hartley 1997), shared by the eight-point algorithm and the homography
// DLT: move the centroid to the origin and scale the mean distance from it to sqrt(2), so the
// linear systems are well conditioned.
#pragma once

#include <cmath>
#include <vector>

#include "hostmath/camera.h"

namespace hostmath::detail {

struct PointSpread {
  Vec2 centroid = Vec2::Zero();
  double mean_distance = 0;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // for collinearity checks
};

inline PointSpread point_spread(const std::vector<Vec2>& x) {
  PointSpread s;
  for (const Vec2& p : x) s.centroid += p;
  s.centroid /= double(x.size());
  for (const Vec2& p : x) {
    s.mean_distance += (p - s.centroid).norm();
    s.covariance += (p - s.centroid) * (p - s.centroid).transpose();
  }
  s.mean_distance /= double(x.size());
  s.covariance /= double(x.size());
  return s;
}

// The similarity taking the points to centroid 0, mean distance sqrt(2) (identity scale for
// points that all coincide).
inline Mat3 normalizing_similarity(const PointSpread& s) {
  double k = s.mean_distance > 0 ? std::sqrt(2.0) / s.mean_distance : 1.0;
  Mat3 T;
  T << k, 0, -k * s.centroid.x(), 0, k, -k * s.centroid.y(), 0, 0, 1;
  return T;
}

}  // namespace hostmath::detail
