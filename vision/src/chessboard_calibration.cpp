#include "vision/chessboard_calibration.h"

#include <filesystem>
#include <sstream>

#include "hostmath/chessboard.h"

namespace vision {

namespace {

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string size_text(hostmath::ImageSize s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

}  // namespace

hostmath::GreyImage to_grey(const rt::Image& image) {
  rt::Image g = image.with_channels(1);
  hostmath::GreyImage out(int(g.width), int(g.height));
  out.pixels = std::move(g.data);
  return out;
}

std::string detect_board_pairs(const std::vector<std::string>& images, hostmath::BoardSize board,
                               double square_size, hostmath::CornerFile& out, std::ostream& log) {
  out.board = board;
  out.square_size = square_size;
  for (size_t i = 0; i + 1 < images.size(); i += 2) {
    std::vector<hostmath::Vec2> corners[2];
    std::string why;
    for (size_t k = 0; k < 2 && why.empty(); ++k) {
      const std::string& path = images[i + k];
      rt::Image image;
      std::string error = rt::read_image(path, image);
      if (!error.empty()) return error;
      hostmath::GreyImage grey = to_grey(image);
      hostmath::ImageSize size{grey.width, grey.height};
      if (out.size.width == 0) out.size = size;
      if (size.width != out.size.width || size.height != out.size.height)
        return path + ": " + size_text(size) + ", the first image is " + size_text(out.size);
      auto found = hostmath::find_chessboard_corners(grey, board);
      if (!found)
        why = file_name(path) + ": " + found.error();
      else
        corners[k] = *found;
    }
    std::string label = file_name(images[i]) + " + " + file_name(images[i + 1]);
    if (!why.empty()) {
      log << "view " << label << ": skipped (" << why << ")\n";
      continue;
    }
    log << "view " << label << ": " << corners[0].size() << " corners\n";
    out.names1.push_back(file_name(images[i]));
    out.names2.push_back(file_name(images[i + 1]));
    out.first.push_back(std::move(corners[0]));
    out.second.push_back(std::move(corners[1]));
  }
  return "";
}

hostmath::Result<hostmath::StereoCalibrationFile> calibrate_corners(
    const hostmath::CornerFile& corners) {
  if (corners.first.size() < 3)
    return hostmath::Error{"calibration needs at least 3 usable views, have " +
                           std::to_string(corners.first.size())};
  auto object = hostmath::chessboard_object_points(corners.board, corners.square_size);
  auto s = hostmath::calibrate_stereo(object, corners.first, corners.second, corners.size);
  if (!s) return hostmath::Error{s.error()};
  auto r = hostmath::rectify_calibrated(*s);
  if (!r) return hostmath::Error{r.error()};
  return hostmath::StereoCalibrationFile{std::move(*s), *r};
}

hostmath::Result<hostmath::StereoCalibrationFile> calibrate_bundled_pairs(
    const std::string& data_dir) {
  std::vector<std::string> images;
  for (const char* id :
       {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"})
    for (const char* side : {"left", "right"})
      images.push_back(data_dir + "/" + side + id + ".jpg");
  std::error_code ec;
  if (!std::filesystem::exists(images[0], ec))
    return hostmath::Error{"the bundled data is not at " + data_dir + "; give --calib FILE"};
  hostmath::CornerFile corners;
  std::ostringstream log;
  std::string e = detect_board_pairs(images, {9, 6}, 25.0, corners, log);
  if (!e.empty()) return hostmath::Error{e};
  return calibrate_corners(corners);
}

}  // namespace vision
