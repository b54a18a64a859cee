// The same undistortion + rectification on the CPU through OpenCV, as a CPU pipeline does it:
// cv::initUndistortRectifyMap once per calibration (fixed-point CV_16SC2 maps, OpenCV's fast
// path), cv::remap per frame with bilinear interpolation and a black border. Built only where
// OpenCV is installed (FX9_HAVE_OPENCV); fx9 bench states the GPU paths against it as a ratio.
#pragma once

#include <memory>
#include <string>

#include "hostmath/calibration_io.h"
#include "runtime/image.h"

namespace vision {

class OpenCvRectifier {
 public:
  explicit OpenCvRectifier(const hostmath::StereoCalibrationFile& calibration);
  ~OpenCvRectifier();

  // The raw image of camera 0 (left) or 1 (right), converted once to 8-bit BGR as a CPU
  // pipeline would hold it; the calibration's size.
  void set_image(int camera, const rt::Image& raw);
  void rectify(int camera);
  // The last rectify() of the camera, RGB.
  rt::Image result(int camera) const;
  // "OpenCV 4.6.0, 2 threads".
  static std::string description();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace vision
