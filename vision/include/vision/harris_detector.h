// The thesis's GPU Harris corner detector (effects/harris_pipeline.fx) as one object: grey ->
// Prewitt products -> Gaussian H -> Gaussian V -> cornerness -> non-maximal suppression on the
// GPU, the corners read back with their response and optionally refined to sub-pixel positions
// by a quadratic fit of the response. fx9 corners drives it; tests compare it with OpenCV.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/chain.h"
#include "runtime/effect.h"
#include "runtime/image.h"

namespace vision {

struct HarrisOptions {
  float k = 0.04f;                 // det - k trace^2
  float threshold = 5e-6f;         // minimum response
  float radius = 2;                // suppression radius, 1..8
  bool circle = true;              // circular window (false: the thesis's square)
  bool bilinear_gaussian = false;  // the 3-fetch Gaussian instead of the exact 5-fetch one
  bool subpixel = false;
  uint32_t width = 0, height = 0;  // processing size (0: the image's)
};

struct Corner {
  double x, y, response;  // pixels of the input image (centres at integers)
};

class HarrisDetector {
 public:
  // Loads `effects_dir`/harris_pipeline.fx; null and `error` (the diagnostics) on failure.
  static std::unique_ptr<HarrisDetector> create(rt::Renderer& renderer,
                                                const std::string& effects_dir, std::string& error);
  // Corners of `image`, strongest first. "" or what failed.
  std::string detect(const rt::Image& image, const HarrisOptions& options,
                     std::vector<Corner>& out);
  // The six techniques once more on the last image, nothing read back (for timing).
  std::string rerun();

  rt::Effect& effect() { return *effect_; }
  const std::vector<std::string>& steps() const { return steps_; }

 private:
  HarrisDetector() = default;
  std::string run(bool read_back);

  rt::Renderer* renderer_ = nullptr;
  std::unique_ptr<rt::Effect> effect_;
  std::unique_ptr<rt::Texture> source_;
  std::unique_ptr<rt::PingPong> targets_;
  std::vector<std::string> steps_;
  rt::Image response_, selected_;
};

}  // namespace vision
