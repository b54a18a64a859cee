// Rectifies a stereo pair through fx9::vision: calibrates the 13 chessboard pairs that come with
// fx9's sources (data/), undistorts and rectifies pair 01 on the GPU with the thesis's fused pass
// (rectify.fx, as installed) on a headless OSMesa context, writes left_rect.png, right_rect.png
// and proof.png, and checks what rectification is for: features matched between the two images
// lie on the same rows. Exit code 0 when they do.
//   rectify_example DATA_DIR OUT_DIR
#include <cstdio>
#include <filesystem>
#include <string>

#include "runtime/device.h"
#include "runtime/image.h"
#include "runtime/renderer.h"
#include "vision/chessboard_calibration.h"
#include "vision/rectification_proof.h"
#include "vision/stereo_rectifier.h"

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: %s DATA_DIR OUT_DIR\n", argv[0]), 2;
  const std::string data = argv[1], out = argv[2];

  // The calibration: chessboard corners found on the host, both cameras and the rig fitted.
  auto calibration = vision::calibrate_bundled_pairs(data);
  if (!calibration) return std::fprintf(stderr, "%s\n", calibration.error().c_str()), 1;
  std::printf("calibrated: reprojection error %.3f px\n", calibration->stereo.rms);

  std::string error;
  auto device = rt::create_device(rt::DeviceKind::OSMesa, error);
  if (!device) return std::fprintf(stderr, "no device: %s\n", error.c_str()), 1;
  rt::Renderer renderer(*device);
  auto rectifier = vision::StereoRectifier::create(renderer, EFFECTS_DIR, *calibration,
                                                   vision::RectifyMode::Fused, error);
  if (!rectifier) return std::fprintf(stderr, "%s\n", error.c_str()), 1;

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  rt::Image rectified[2];
  const char* names[2][2] = {{"left01.jpg", "left_rect.png"}, {"right01.jpg", "right_rect.png"}};
  for (int camera = 0; camera < 2; ++camera) {
    rt::Image raw;
    if (!(error = rt::read_image(data + "/" + names[camera][0], raw)).empty() ||
        !(error = rectifier->upload(camera, raw)).empty() ||
        !(error = rectifier->render(camera)).empty())
      return std::fprintf(stderr, "%s\n", error.c_str()), 1;
    rectified[camera] = rectifier->read_back(camera);
    if (!(error = rt::write_image(out + "/" + names[camera][1], rectified[camera])).empty())
      return std::fprintf(stderr, "%s\n", error.c_str()), 1;
  }

  vision::RowCheck rows = vision::check_rows(rectified[0], rectified[1]);
  error = rt::write_image(out + "/proof.png",
                          vision::rectification_proof(rectified[0], rectified[1], rows));
  if (!error.empty()) return std::fprintf(stderr, "%s\n", error.c_str()), 1;
  std::printf("%s\nwrote %s/left_rect.png, right_rect.png, proof.png (%ux%u)\n",
              device->description().c_str(), out.c_str(), rectifier->width(), rectifier->height());
  std::printf("%zu features matched, vertical disparity median %.3f px\n", rows.matches.size(),
              rows.median_dy);
  return rows.matches.size() >= 20 && rows.median_dy < 0.5 ? 0 : 1;
}
