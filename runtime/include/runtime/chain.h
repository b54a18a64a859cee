// A render-to-texture chain with two ping-pong targets, as D3D9 image-processing code keeps:
// each step renders into write() and the next step reads it through read().
#pragma once

#include <memory>

#include "runtime/renderer.h"
#include "runtime/texture.h"

namespace rt {

class PingPong {
 public:
  PingPong(const Device& device, Format format, uint32_t width, uint32_t height)
      : a_(std::make_unique<Texture>(device, TextureType::Tex2D, format, width, height)),
        b_(std::make_unique<Texture>(device, TextureType::Tex2D, format, width, height)) {}
  Texture& write() { return *a_; }
  Texture& read() { return *b_; }
  // After a step: what was written becomes what the next step reads.
  void swap() { std::swap(a_, b_); }
  // Makes write() render target 0 (and the viewport its size).
  std::string bind(Renderer& r) {
    std::string err = r.set_render_target(0, &write());
    return err.empty() ? r.check_framebuffer() : err;
  }

 private:
  std::unique_ptr<Texture> a_, b_;
};

}  // namespace rt
