// The fused undistort + rectify of effects/rectify.fx (aLive_UndistortRectify) written directly in
// GL 4.5 and GLSL 4.50, as a porter would write it without fx9: one program, one uniform block,
// one framebuffer per camera. fx9 bench runs it beside the effect to state the runtime's
// overhead as a ratio; the tests check that both give the same pixels.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "hostmath/calibration_io.h"
#include "runtime/device.h"
#include "runtime/image.h"

namespace vision {

class GlRectifier {
 public:
  // Null and `error` (the GLSL log) on failure. Output has the calibration's image size.
  static std::unique_ptr<GlRectifier> create(rt::Device& device,
                                             const hostmath::StereoCalibrationFile& calibration,
                                             std::string& error);
  ~GlRectifier();
  GlRectifier(const GlRectifier&) = delete;
  GlRectifier& operator=(const GlRectifier&) = delete;

  // The raw image of camera 0 (left) or 1 (right), any size (sampled in normalised coordinates).
  void upload(int camera, const rt::Image& raw);
  // One full-screen triangle into the camera's RGBA8 target. It leaves its program, framebuffer
  // and bindings bound: a renderer drawing next must call invalidate_gl_state().
  std::string render(int camera);
  // The last render of the camera, RGB.
  rt::Image read_back(int camera);

 private:
  explicit GlRectifier(rt::Device& device) : device_(device) {}

  rt::Device& device_;
  uint32_t width_ = 0, height_ = 0;
  GLuint program_ = 0, vao_ = 0;
  std::array<GLuint, 2> raw_{}, target_{}, framebuffer_{}, uniforms_{};
};

}  // namespace vision
