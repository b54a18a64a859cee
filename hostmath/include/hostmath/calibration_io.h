// Calibration files. OpenCV FileStorage XML (<opencv_storage> with opencv-matrix nodes and
// scalars) read and written through tinyxml2, its YAML form read through libyaml, and on top of
// it fx9's stereo calibration file: OpenCV's stereo_calib names (M1 D1 M2 D2 R T E F R1 R2 P1 P2) plus image_width, image_height,
// the reprojection errors and the two backward homographies (rectifiedToOriginal1/2) that the
// rectification effect takes. OpenCV reads the file as it is (cv::FileStorage).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "hostmath/calibration.h"
#include "hostmath/rectify.h"

namespace hostmath {

// Every top-level matrix and number of an OpenCV FileStorage file (numbers as 1x1), XML or YAML
// (`%YAML:1.0` with !!opencv-matrix nodes, as cv::FileStorage writes .yml), told apart by content
// as OpenCV does. Fails with "file:line: error: message" on unreadable files, XML or YAML errors,
// matrices whose data does not match rows x cols, unsupported element types.
using StorageEntries = std::map<std::string, Eigen::MatrixXd>;
Result<StorageEntries> read_opencv_storage(const std::string& path);
// Entries in the given order; the file is written atomically (temporary + rename). Returns "" or
// the error.
std::string write_opencv_storage(const std::string& path,
                                 const std::vector<std::pair<std::string, Eigen::MatrixXd>>& entries);

// One camera: camera_matrix + distortion_coefficients (OpenCV's calibration sample names; K and D
// are accepted too), image_width / image_height when present.
struct CameraIntrinsics {
  Mat3 K;
  Distortion distortion;
  ImageSize size;
};
Result<CameraIntrinsics> read_camera_intrinsics(const std::string& path);
std::string write_camera_intrinsics(const std::string& path, const CameraCalibration& camera);

struct StereoCalibrationFile {
  StereoCalibration stereo;    // K, D, R, T, E, F, sizes and rms (board poses are not stored)
  Rectification rectification;
};
Result<StereoCalibrationFile> read_stereo_calibration(const std::string& path);
std::string write_stereo_calibration(const std::string& path, const StereoCalibration& stereo,
                                     const Rectification& rectification);

}  // namespace hostmath
