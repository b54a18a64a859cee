#include "vision/opencv_rectifier.h"

#include <Eigen/Core>  // before OpenCV's eigen.hpp, which needs it
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

namespace vision {

struct OpenCvRectifier::State {
  cv::Mat map1[2], map2[2];  // CV_16SC2 + CV_16UC1: integer positions and interpolation weights
  cv::Mat raw[2], rectified[2];
};

OpenCvRectifier::OpenCvRectifier(const hostmath::StereoCalibrationFile& c)
    : state_(std::make_unique<State>()) {
  for (int k = 0; k < 2; ++k) {
    const auto& cam = k == 0 ? c.stereo.first : c.stereo.second;
    // OpenCV's R_i (camera frame -> rectified frame) and new camera matrix A_i: the same map as
    // fx9's rectified_to_original homography followed by the lens model.
    hostmath::Mat3 R = k == 0 ? c.rectification.R
                              : hostmath::Mat3(c.rectification.R * c.stereo.relative.R.transpose());
    hostmath::Mat3 A = k == 0 ? c.rectification.A1 : c.rectification.A2;
    cv::Mat K, Rc, Ac;
    cv::eigen2cv(cam.K, K), cv::eigen2cv(R, Rc), cv::eigen2cv(A, Ac);
    cv::Mat D = (cv::Mat_<double>(1, 5) << cam.distortion.k1, cam.distortion.k2, cam.distortion.p1,
                 cam.distortion.p2, cam.distortion.k3);
    cv::initUndistortRectifyMap(K, D, Rc, Ac, {cam.size.width, cam.size.height}, CV_16SC2,
                                state_->map1[k], state_->map2[k]);
  }
}

OpenCvRectifier::~OpenCvRectifier() = default;

void OpenCvRectifier::set_image(int camera, const rt::Image& raw) {
  rt::Image rgb = raw.with_channels(3);
  cv::Mat f(int(rgb.height), int(rgb.width), CV_32FC3, rgb.data.data());
  cv::Mat bgr;
  cv::cvtColor(f, bgr, cv::COLOR_RGB2BGR);
  bgr.convertTo(state_->raw[camera], CV_8UC3, 255.0);
}

void OpenCvRectifier::rectify(int camera) {
  cv::remap(state_->raw[camera], state_->rectified[camera], state_->map1[camera],
            state_->map2[camera], cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar());
}

rt::Image OpenCvRectifier::result(int camera) const {
  const cv::Mat& m = state_->rectified[camera];
  rt::Image out(uint32_t(m.cols), uint32_t(m.rows), 3);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const cv::Vec3b& bgr = m.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)
        out.at(uint32_t(x), uint32_t(y), uint32_t(c)) = bgr[2 - c] / 255.0f;
    }
  return out;
}

std::string OpenCvRectifier::description() {
  return "OpenCV " CV_VERSION ", " + std::to_string(cv::getNumThreads()) + " threads";
}

}  // namespace vision
