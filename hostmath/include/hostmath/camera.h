// The pinhole camera: K from focal lengths, skew and principal point; P = K [R | t]; the RQ
// decomposition of a 3x4 P back into K, R, t and its optical centre; projection; linear
// triangulation. Pixels follow OpenCV's convention (x right, y down, integer = pixel centre).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // homogeneous(), hnormalized()
#include <vector>

#include "hostmath/result.h"

namespace hostmath {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat34 = Eigen::Matrix<double, 3, 4>;

// A rigid motion taking world (or first-camera) coordinates into a camera's: X_c = R X + t.
struct Pose {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
};

Mat3 intrinsic_matrix(double fx, double fy, double cx, double cy, double skew = 0.0);
Mat34 projection_matrix(const Mat3& K, const Pose& pose);

struct CameraDecomposition {
  Mat3 K;       // upper triangular, positive diagonal, K(2,2) = 1
  Pose pose;    // R a proper rotation (det +1)
  Vec3 centre;  // the optical centre in world coordinates: P (centre, 1) = 0
};
// Fails on a P whose left 3x3 block is singular (a camera at infinity).
Result<CameraDecomposition> decompose_projection(const Mat34& P);

// The centre of any finite camera; fails when the left 3x3 block is singular.
Result<Vec3> optical_centre(const Mat34& P);

// Fails when K is singular (a zero focal length) or not upper triangular with K(2,2) != 0.
Result<Mat3> inverse_intrinsics(const Mat3& K);

Vec2 project(const Mat34& P, const Vec3& X);
// Depth of X along the camera's viewing direction (positive in front of the camera).
double depth(const Mat34& P, const Vec3& X);

// Linear (DLT) triangulation of one correspondence; fails when the two rays are parallel
// (coincident centres or a point at infinity).
Result<Vec3> triangulate(const Mat34& P1, const Mat34& P2, const Vec2& x1, const Vec2& x2);

// Rodrigues: rotation vector (axis * angle) <-> rotation matrix.
Mat3 rotation_from_vector(const Vec3& r);
Vec3 vector_from_rotation(const Mat3& R);

}  // namespace hostmath
