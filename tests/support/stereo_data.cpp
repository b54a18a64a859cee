#include "stereo_data.h"

#include <gtest/gtest.h>

#include "runtime/image.h"

namespace fx9test {

std::vector<std::string> stereo_view_ids() {
  return {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"};
}

std::string data_path(const std::string& name) { return std::string(FX9_SOURCE_DIR) + "/data/" + name; }

hostmath::GreyImage load_grey(const std::string& path) {
  rt::Image image;
  std::string error = rt::read_image(path, image);
  EXPECT_EQ(error, "");
  rt::Image grey = image.with_channels(1);
  hostmath::GreyImage out(int(grey.width), int(grey.height));
  out.pixels = grey.data;
  return out;
}

const StereoCorners& detected_stereo_corners() {
  static const StereoCorners corners = [] {
    StereoCorners c;
    for (const std::string& id : stereo_view_ids()) {
      auto l = hostmath::find_chessboard_corners(load_grey(data_path("left" + id + ".jpg")), kBoard);
      auto r = hostmath::find_chessboard_corners(load_grey(data_path("right" + id + ".jpg")), kBoard);
      EXPECT_TRUE(l.ok()) << "left" << id << ": " << l.error();
      EXPECT_TRUE(r.ok()) << "right" << id << ": " << r.error();
      if (l && r) c.left.push_back(*l), c.right.push_back(*r);
    }
    return c;
  }();
  return corners;
}

const hostmath::StereoCalibration& stereo_calibration() {
  static const hostmath::StereoCalibration calibration = [] {
    const StereoCorners& c = detected_stereo_corners();
    auto s = hostmath::calibrate_stereo(hostmath::chessboard_object_points(kBoard, kSquareMm),
                                        c.left, c.right, kImageSize);
    EXPECT_TRUE(s.ok()) << s.error();
    return s.ok() ? *s : hostmath::StereoCalibration{};
  }();
  return calibration;
}

void undistorted_correspondences(std::vector<hostmath::Vec2>& first, std::vector<hostmath::Vec2>& second) {
  const StereoCorners& c = detected_stereo_corners();
  const hostmath::StereoCalibration& s = stereo_calibration();
  for (size_t v = 0; v < c.left.size(); ++v)
    for (size_t i = 0; i < c.left[v].size(); ++i) {
      auto a = hostmath::undistort_pixel(s.first.K, s.first.distortion, c.left[v][i]);
      auto b = hostmath::undistort_pixel(s.second.K, s.second.distortion, c.right[v][i]);
      EXPECT_TRUE(a.ok() && b.ok()) << "view " << v << " corner " << i;
      if (a && b) first.push_back(*a), second.push_back(*b);
    }
}

}  // namespace fx9test
