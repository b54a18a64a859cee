// View interpolation on the GPU (effects/synthesis.fx) from a StereoMatcher's resident views
// and disparity maps: warp both views to a position between the cameras, resolve occlusions by
// depth order, blend, fill what neither view sees.
#pragma once

#include <memory>
#include <string>

#include "runtime/image.h"
#include "runtime/texture.h"
#include "vision/stereo_matcher.h"

namespace vision {

struct SynthesisOptions {
  float alpha = 0.5f;  // 0 the left camera, 1 the right
  bool use_left = true, use_right = true;
  float blend_tolerance = 1.0f;
};

class ViewSynthesizer {
 public:
  static std::unique_ptr<ViewSynthesizer> create(rt::Renderer& renderer,
                                                 const std::string& effects_dir, uint32_t width,
                                                 uint32_t height, std::string& error);
  // `matcher` has matched a pair of this size with right_view (both maps); renders the view
  // into the synthesizer's target. read_back() returns it (RGB).
  std::string render(StereoMatcher& matcher, int disparities, const SynthesisOptions& options);
  rt::Image read_back();
  rt::Effect& effect() { return *effect_; }

 private:
  ViewSynthesizer() = default;
  rt::Renderer* renderer_ = nullptr;
  std::unique_ptr<rt::Effect> effect_;
  uint32_t width_ = 0, height_ = 0;
  std::unique_ptr<rt::Texture> warped_, view_;
};

// Peak signal-to-noise ratio in dB of `a` against `b` (RGB, 0..1; pixels within `border` of the
// left and right edges left out), infinity when they are equal.
double psnr(const rt::Image& a, const rt::Image& b, uint32_t border = 0);

}  // namespace vision
