// fx9 calibrate: a stereo calibration from chessboard image pairs (or a corner file), written as
// an OpenCV-readable XML file; --check prints the residuals that say whether it is any good.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "fx9/atomic_file.h"
#include "hostmath/calibration_io.h"
#include "hostmath/corner_file.h"
#include "hostmath/epipolar.h"
#include "runtime/image.h"
#include "vision/chessboard_calibration.h"

namespace fx9_tools {

namespace {

struct CalibrateArgs {
  std::vector<std::string> images;  // left right left right ...
  std::string board = "9x6";
  double square = 25.0;
  std::string corners_in, corners_out, output, calibration_in, set_args;
  bool check = false;
};

int fail(const std::string& message, int code = 2) {
  std::cerr << "fx9 calibrate: error: " << message << "\n";
  return code;
}

struct Residuals {
  double epipolar_mean = 0, epipolar_max = 0, vertical_mean = 0, vertical_max = 0;
  size_t points = 0;
};

Residuals residuals(const hostmath::StereoCalibration& s, const hostmath::Rectification& r,
                    const hostmath::CornerFile& c) {
  Residuals out;
  for (size_t v = 0; v < c.first.size(); ++v)
    for (size_t i = 0; i < c.first[v].size(); ++i) {
      auto a = hostmath::undistort_pixel(s.first.K, s.first.distortion, c.first[v][i]);
      auto b = hostmath::undistort_pixel(s.second.K, s.second.distortion, c.second[v][i]);
      if (!a || !b) continue;
      double e = 0.5 * (hostmath::epipolar_line_distance(s.F, *a, *b) +
                        hostmath::epipolar_line_distance(s.F.transpose(), *b, *a));
      double dy = std::abs((r.T1 * a->homogeneous()).hnormalized().y() -
                           (r.T2 * b->homogeneous()).hnormalized().y());
      out.epipolar_mean += e, out.epipolar_max = std::max(out.epipolar_max, e);
      out.vertical_mean += dy, out.vertical_max = std::max(out.vertical_max, dy);
      ++out.points;
    }
  if (out.points) out.epipolar_mean /= double(out.points), out.vertical_mean /= double(out.points);
  return out;
}

// The --set options of effects/rectify.fx (aLive_UndistortRectify) for one camera: the
// backward homography as a row-vector float3x3 (HLSL rows = H^T) and the lens.
std::string effect_set_args(const hostmath::Mat3& rectified_to_original, const hostmath::Mat3& K,
                            const hostmath::Distortion& d, hostmath::ImageSize size) {
  std::ostringstream s;
  s.precision(10);
  s << "--set imageSize=" << size.width << "," << size.height << " --set rectifiedToOriginal=";
  hostmath::Mat3 m = rectified_to_original.transpose();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s << m(r, c) << (r == 2 && c == 2 ? "" : ",");
  s << " --set cameraIntrinsics=" << K(0, 0) << "," << K(1, 1) << "," << K(0, 2) << "," << K(1, 2)
    << " --set radialDistortion=" << d.k1 << "," << d.k2 << "," << d.k3
    << " --set tangentialDistortion=" << d.p1 << "," << d.p2 << "\n";
  return s.str();
}

int run_calibrate(const CalibrateArgs& a) {
  hostmath::BoardSize board;
  char x = 0, extra = 0;
  std::istringstream bs(a.board);
  if (!(bs >> board.columns >> x >> board.rows) || x != 'x' || (bs >> extra) || board.columns < 2 ||
      board.rows < 2)
    return fail("--board takes COLUMNSxROWS inner corners (e.g. 9x6), got '" + a.board + "'");
  if (!(a.square > 0)) return fail("--square must be positive");
  if (a.images.size() % 2) return fail("images come in pairs: LEFT RIGHT [LEFT RIGHT ...]");
  if (a.corners_in.empty() == a.images.empty())
    return fail(a.images.empty() ? "give image pairs or --corners FILE" : "give image pairs or --corners, not both");
  if (a.output.empty() && !a.check) return fail("nothing to do: give -o FILE and/or --check");
  if (!a.calibration_in.empty() && !a.output.empty())
    return fail("--calibration checks an existing file; it takes no -o");

  hostmath::CornerFile corners;
  if (!a.corners_in.empty()) {
    auto c = hostmath::read_corner_file(a.corners_in);
    if (!c) return fail(c.error());
    corners = *c;
  } else {
    std::string e = vision::detect_board_pairs(a.images, board, a.square, corners, std::cout);
    if (!e.empty()) return fail(e);
  }
  if (!a.corners_out.empty()) {
    std::string e = hostmath::write_corner_file(a.corners_out, corners);
    if (!e.empty()) return fail(e);
  }

  hostmath::StereoCalibration stereo;
  hostmath::Rectification rect;
  if (!a.calibration_in.empty()) {
    auto file = hostmath::read_stereo_calibration(a.calibration_in);
    if (!file) return fail(file.error());
    stereo = file->stereo;
    rect = file->rectification;
  } else {
    auto c = vision::calibrate_corners(corners);
    if (!c) return fail(c.error(), 1);
    stereo = c->stereo;
    rect = c->rectification;
    const auto* s = &stereo;
    std::printf("calibrated %zu views: camera 1 f (%.2f, %.2f) c (%.2f, %.2f), camera 2 f (%.2f, %.2f) "
                "c (%.2f, %.2f), baseline %.2f\n",
                corners.first.size(), s->first.K(0, 0), s->first.K(1, 1), s->first.K(0, 2),
                s->first.K(1, 2), s->second.K(0, 0), s->second.K(1, 1), s->second.K(0, 2),
                s->second.K(1, 2), s->relative.t.norm());
  }
  if (a.check) {
    Residuals r = residuals(stereo, rect, corners);
    std::printf("reprojection error: camera 1 %.3f px, camera 2 %.3f px, stereo %.3f px%s\n",
                stereo.first.rms, stereo.second.rms, stereo.rms,
                a.calibration_in.empty() ? "" : " (as stored in the file)");
    std::printf("epipolar distance: mean %.3f px, max %.3f px (%zu corners)\n", r.epipolar_mean,
                r.epipolar_max, r.points);
    std::printf("rectified vertical disparity: mean %.3f px, max %.3f px\n", r.vertical_mean,
                r.vertical_max);
  }
  if (!a.output.empty()) {
    std::string e = hostmath::write_stereo_calibration(a.output, stereo, rect);
    if (!e.empty()) return fail(e);
    std::cout << "wrote " << a.output << "\n";
  }
  if (!a.set_args.empty()) {
    for (int k = 1; k <= 2; ++k) {
      const auto& cam = k == 1 ? stereo.first : stereo.second;
      std::string text = effect_set_args(k == 1 ? rect.rectified_to_original1() : rect.rectified_to_original2(),
                                         cam.K, cam.distortion, cam.size);
      std::string path = a.set_args + std::to_string(k) + ".args";
      if (!fx9::write_file_atomically(path, text)) return fail(path + ": cannot write the file");
    }
  }
  return 0;
}

}  // namespace

void register_calibrate(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "stereo calibration from chessboard image pairs (LEFT RIGHT ...) or a corner file");
  cmd->add_option("images", args->images, "image pairs: LEFT RIGHT [LEFT RIGHT ...]");
  cmd->add_option("--board", args->board, "inner corners COLUMNSxROWS (default 9x6)");
  cmd->add_option("--square", args->square, "square size; T comes out in this unit (default 25)");
  cmd->add_option("--corners", args->corners_in, "read corners from this fx9 corner file instead of images");
  cmd->add_option("--write-corners", args->corners_out, "write the detected corners to this file");
  cmd->add_option("-o,--output", args->output, "write the stereo calibration (OpenCV XML) here");
  cmd->add_flag("--check", args->check, "print reprojection, epipolar and rectification residuals");
  cmd->add_option("--calibration", args->calibration_in, "with --check: check this calibration file");
  cmd->add_option("--set-args", args->set_args,
                  "write PREFIX1.args / PREFIX2.args: the --set options of effects/rectify.fx");
  cmd->callback([args, &exit_code] { exit_code = run_calibrate(*args); });
}

}  // namespace fx9_tools
