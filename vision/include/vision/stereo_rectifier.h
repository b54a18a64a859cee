// A calibrated stereo pair undistorted and rectified on the GPU through effects/rectify.fx, with
// both cameras' raw and rectified images resident in textures, in one of three ways that give
// the same picture:
//   Fused    one pass: homography then lens model per pixel (aLive_UndistortRectify)
//   TwoPass  distortion correction into a float texture, then the homography (the thesis's order:
//            aLive_DistortionCorrection, aLive_Rectification)
//   Map      one point fetch of a precomputed G32R32F backward map, then the bilinear fetch
//            (aLive_MapRectify; the map is computed on the host once per calibration)
#pragma once

#include <array>
#include <memory>
#include <string>

#include "hostmath/calibration_io.h"
#include "runtime/effect.h"
#include "runtime/image.h"
#include "runtime/texture.h"

namespace vision {

enum class RectifyMode { Fused, TwoPass, Map };
const char* rectify_mode_name(RectifyMode mode);

class StereoRectifier {
 public:
  // Loads `effects_dir`/rectify.fx; the output has the calibration's image size. Null and
  // `error` (with the effect's diagnostics) on failure.
  static std::unique_ptr<StereoRectifier> create(rt::Renderer& renderer,
                                                 const std::string& effects_dir,
                                                 const hostmath::StereoCalibrationFile& calibration,
                                                 RectifyMode mode, std::string& error);

  // The raw image of camera 0 (left) or 1 (right) into its texture. Any size: the effect samples
  // in normalised coordinates, so an image of another size than the calibration's is scaled
  // (callers refuse that unless asked).
  std::string upload(int camera, const rt::Image& raw);
  // Renders the camera's rectified image into its A8R8G8B8 target (8 bits, as written to PNG).
  std::string render(int camera);
  // The last render of the camera, RGB.
  rt::Image read_back(int camera);
  // The camera's rectified image where render() left it (for passes that follow on the GPU).
  rt::Texture& target(int camera) { return *target_[size_t(camera)]; }

  rt::Effect& effect() { return *effect_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

 private:
  StereoRectifier() = default;
  std::string set_camera(int camera);

  rt::Renderer* renderer_ = nullptr;
  std::unique_ptr<rt::Effect> effect_;
  RectifyMode mode_ = RectifyMode::Fused;
  uint32_t width_ = 0, height_ = 0;
  hostmath::StereoCalibrationFile calibration_;
  std::array<std::unique_ptr<rt::Texture>, 2> raw_, target_, map_;
  std::unique_ptr<rt::Texture> intermediate_;  // TwoPass: the undistorted image
};

// The fused backward map of one camera as a 2-channel image: texel (x, y) holds the raw pixel
// that rectified pixel (x, y) samples (pixel centres at integers).
rt::Image backward_map(const hostmath::StereoCalibrationFile& calibration, int camera);

}  // namespace vision
