// Camera calibration from views of a planar target (a chessboard): Zhang's closed form
// (Z. Zhang, "A flexible new technique for camera calibration", PAMI 22(11), 2000) for a start,
// then Levenberg-Marquardt over intrinsics, distortion (k1, k2, p1, p2, k3) and every view's
// pose, minimizing the reprojection error; and the stereo extrinsics between two calibrated
// cameras that saw the same boards. Zero skew, as OpenCV's calibrateCamera.
#pragma once

#include <vector>

#include "hostmath/camera.h"
#include "hostmath/distortion.h"
#include "hostmath/rectify.h"

namespace hostmath {

// Pixel of world point X seen by camera (K, d) at `pose`.
Vec2 project_point(const Mat3& K, const Distortion& d, const Pose& pose, const Vec3& X);

// Normalized DLT homography: to ~ H from (for points on z = 0, from = (X, Y)). Fails on fewer
// than 4 points or a degenerate (collinear) configuration.
Result<Mat3> homography_dlt(const std::vector<Vec2>& from, const std::vector<Vec2>& to);

struct CameraCalibration {
  ImageSize size;
  Mat3 K = Mat3::Identity();
  Distortion distortion;
  std::vector<Pose> views;  // board -> camera, per view
  double rms = 0;           // reprojection error, sqrt(mean squared pixel distance)
};

// `object` holds the target's points (z = 0), `views[v]` their pixels in view v (same order).
// Needs at least 3 views in general position. Fails with the reason (too few views, a view
// with the wrong number of points, a degenerate homography, no convergence).
Result<CameraCalibration> calibrate_camera(const std::vector<Vec3>& object,
                                           const std::vector<std::vector<Vec2>>& views,
                                           ImageSize size);

// Reprojection error (sqrt of the mean squared distance) of a calibration on its views.
double reprojection_rms(const CameraCalibration& camera, const std::vector<Vec3>& object,
                        const std::vector<std::vector<Vec2>>& views);

struct StereoCalibration {
  CameraCalibration first, second;
  Pose relative;  // first camera -> second camera: X2 = R X1 + T (OpenCV's R, T)
  Mat3 E, F;      // x2^T F x1 = 0 on ideal (undistorted) pixels
  double rms = 0; // reprojection error over both cameras with the joint poses
};

// Calibrates each camera, refines the relative pose and the first camera's board poses with
// both cameras' intrinsics held (OpenCV's CALIB_FIX_INTRINSIC), then everything jointly: both
// cameras' intrinsics and lenses, the rig and the board poses (stereoCalibrate's default).
// `first.rms` and `second.rms` are each camera's reprojection error with the joint poses.
Result<StereoCalibration> calibrate_stereo(const std::vector<Vec3>& object,
                                           const std::vector<std::vector<Vec2>>& views1,
                                           const std::vector<std::vector<Vec2>>& views2,
                                           ImageSize size);

// The same cameras for their images resampled to `size` (each axis on its own, pixel centres
// kept: x' + 1/2 = s (x + 1/2)): K scales, lenses, the rig and the board poses do not change;
// F follows the new K, the reprojection errors scale with the mean of the two factors.
StereoCalibration scale_calibration(const StereoCalibration& stereo, ImageSize size);

// The rectification of a stereo calibration: P1 = K1 [I | 0], P2 = K2 [R | T].
Result<Rectification> rectify_calibrated(const StereoCalibration& stereo);

}  // namespace hostmath
