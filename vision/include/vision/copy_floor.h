// The bench's floor: a point-sampled full-screen copy of each image of a pair (8-bit, as the
// rectifiers' targets), the least any full-screen pass costs on a device. fx9 bench times it
// first and states every other figure also as a multiple of it.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "runtime/effect.h"
#include "runtime/image.h"
#include "runtime/renderer.h"
#include "runtime/texture.h"

namespace vision {

class CopyFloor {
 public:
  // Two width x height A8R8G8B8 sources and one target; null and `error` on failure.
  static std::unique_ptr<CopyFloor> create(rt::Renderer& renderer, uint32_t width, uint32_t height,
                                           std::string& error);
  // Image 0 or 1 into its source texture (the sources' size).
  std::string upload(int image, const rt::Image& picture);
  // Both images copied into the target, one pass each; "" or what failed.
  std::string render();
  // The target after render(): the last image copied (image 1), RGB.
  rt::Image read_back();

 private:
  CopyFloor() = default;
  rt::Renderer* renderer_ = nullptr;
  std::unique_ptr<rt::Effect> effect_;
  std::array<std::unique_ptr<rt::Texture>, 2> source_;
  std::unique_ptr<rt::Texture> target_;
};

}  // namespace vision
