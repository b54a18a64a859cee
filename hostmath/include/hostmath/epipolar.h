// Two-view geometry. F relates image 1 to image 2 as x2^T F x1 = 0 (OpenCV's order for
// findFundamentalMat(points1, points2)); F is returned with unit Frobenius norm.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hostmath/camera.h"

namespace hostmath {

// Hartley-normalized eight-point algorithm (n >= 8) with rank 2 enforced by zeroing the smallest
// singular value. Fails on fewer than 8 points, coincident or collinear points, and
// configurations whose linear system has rank < 8 (e.g. cameras with the same centre, where the
// points are related by a homography and F is not determined).
Result<Mat3> fundamental_eight_point(const std::vector<Vec2>& x1, const std::vector<Vec2>& x2);

// Squared first-order geometric error (Sampson), in px^2.
double sampson_error(const Mat3& F, const Vec2& x1, const Vec2& x2);
// Distance (px) of x2 from x1's epipolar line F x1 in image 2.
double epipolar_line_distance(const Mat3& F, const Vec2& x1, const Vec2& x2);
// Mean of the squared distances of each point from the other's epipolar line, in px^2.
double symmetric_epipolar_error(const Mat3& F, const Vec2& x1, const Vec2& x2);
// Mean over all correspondences and both images of the point-to-epipolar-line distance (px).
double mean_epipolar_distance(const Mat3& F, const std::vector<Vec2>& x1,
                              const std::vector<Vec2>& x2);

enum class EpipolarMetric { Sampson, Symmetric };

struct RansacOptions {
  double threshold_px = 1.0;  // a correspondence is an inlier when its error < threshold^2
  double confidence = 0.999;  // stop once an outlier-free sample was drawn with this probability
  int max_iterations = 5000;
  uint64_t seed = 0x5eed;  // same seed, same input -> same result
  EpipolarMetric metric = EpipolarMetric::Sampson;
};

struct RansacResult {
  Mat3 F;
  std::vector<bool> inliers;
  size_t inlier_count = 0;
  int iterations = 0;  // samples drawn (adaptive: fewer when the inlier ratio is high)
};

// RANSAC over eight-point samples; the winner is refitted on its inliers (repeatedly, until the
// inlier set stops changing). Fails when no sample yields at least eight inliers.
Result<RansacResult> fundamental_ransac(const std::vector<Vec2>& x1, const std::vector<Vec2>& x2,
                                        const RansacOptions& options = {});

// Epipoles as homogeneous vectors: F e1 = 0 (image 1), F^T e2 = 0 (image 2), scaled to unit
// norm. Fails unless F has rank 2.
struct Epipoles {
  Vec3 e1, e2;
};
Result<Epipoles> epipoles(const Mat3& F);

// Focal lengths of both cameras from F and known principal points (Bougnoux 1998), assuming
// square pixels and zero skew. Fails where the formula is singular or gives f^2 <= 0 (optical
// axes that meet, e.g. pure forward motion, or noise larger than the signal).
struct FocalLengths {
  double f1 = 0, f2 = 0;
};
Result<FocalLengths> bougnoux_focal_lengths(const Mat3& F, const Vec2& principal_point1,
                                            const Vec2& principal_point2);

// E = K2^T F K1, scaled to unit Frobenius norm. Fails on a singular K.
Result<Mat3> essential_from_fundamental(const Mat3& F, const Mat3& K1, const Mat3& K2);
// E = [t]x R of the motion from camera 1 to camera 2 (X2 = R X1 + t), unscaled.
Mat3 essential_from_pose(const Pose& pose);
// F = K2^-T E K1^-1, unit norm.
Result<Mat3> fundamental_from_essential(const Mat3& E, const Mat3& K1, const Mat3& K2);
// F of two projection matrices: F = [e2]x P2 P1^+.
Result<Mat3> fundamental_from_projections(const Mat34& P1, const Mat34& P2);

// The four (R, t) factorizations of E (t of unit length): (R1, t), (R1, -t), (R2, t), (R2, -t).
// Fails when E does not have two non-zero singular values.
Result<std::array<Pose, 4>> decompose_essential(const Mat3& E);

// The factorization that puts the triangulated correspondences in front of both cameras
// (P1 = K1 [I | 0], P2 = K2 [R | t]). Fails when no candidate has a clear majority.
struct PoseChoice {
  Pose pose;
  size_t points_in_front = 0;
};
Result<PoseChoice> pose_from_essential(const Mat3& E, const Mat3& K1, const Mat3& K2,
                                       const std::vector<Vec2>& x1, const std::vector<Vec2>& x2);

Mat3 cross_matrix(const Vec3& v);  // [v]x: [v]x w = v x w

}  // namespace hostmath
