// The real chessboard stereo pairs in data/ (opencv-doc 4.6.0: left/right 01..14 without 10,
// 640x480, 9x6 inner corners, 25 mm squares), their detected corners and the stereo calibration
// computed from them; each computed once per test program.
#pragma once

#include <string>
#include <vector>

#include "hostmath/calibration.h"
#include "hostmath/chessboard.h"

namespace fx9test {

constexpr hostmath::BoardSize kBoard{9, 6};
constexpr double kSquareMm = 25.0;
constexpr hostmath::ImageSize kImageSize{640, 480};

std::vector<std::string> stereo_view_ids();  // "01", "02", ..., "14" (no "10")
std::string data_path(const std::string& name);
hostmath::GreyImage load_grey(const std::string& path);  // fails the test if unreadable

struct StereoCorners {
  std::vector<std::vector<hostmath::Vec2>> left, right;  // per view, board order
};
const StereoCorners& detected_stereo_corners();
const hostmath::StereoCalibration& stereo_calibration();
// Every corner of every view as a correspondence, undistorted to ideal pixels of each camera
// with stereo_calibration()'s lens models.
void undistorted_correspondences(std::vector<hostmath::Vec2>& first, std::vector<hostmath::Vec2>& second);

}  // namespace fx9test
