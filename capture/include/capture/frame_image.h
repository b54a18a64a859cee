// Frames as fx9 images: on the host (mono and RGB as they are, scaled to 0..1), and on the GPU,
// where Bayer frames upload as they arrived (L8, L16) and effects/bayer.fx demosaics them.
#pragma once

#include <memory>
#include <string>

#include "capture/frame.h"
#include "runtime/effect.h"
#include "runtime/image.h"
#include "runtime/renderer.h"
#include "runtime/texture.h"

namespace capture {

// Mono: 1 channel; RGB8: 3; Bayer: its raw samples, 1 channel (not demosaiced).
rt::Image to_image(const Frame& frame);

enum class DemosaicMethod { Bilinear, Malvar };

class Demosaicer {
 public:
  // Loads `effects_dir`/bayer.fx; `grey` picks the luminance techniques (the corner path).
  static std::unique_ptr<Demosaicer> create(rt::Renderer& renderer, const std::string& effects_dir,
                                            DemosaicMethod method, bool grey, std::string& error);
  // Uploads a Bayer frame's samples as they are and demosaics them into an A32B32G32R32F target
  // of the frame's size; "" or what went wrong (a frame that is not Bayer, under 3x3).
  std::string run(const Frame& frame);
  rt::Texture& target() { return *target_; }
  // The last result on the host: RGB, or 1 channel for grey.
  rt::Image read_back();

 private:
  Demosaicer() = default;
  rt::Renderer* renderer_ = nullptr;
  std::unique_ptr<rt::Effect> effect_;
  std::string technique_;
  bool grey_ = false;
  std::unique_ptr<rt::Texture> raw_, target_;
};

}  // namespace capture
