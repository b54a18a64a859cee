// Dense stereo matching of a rectified pair on the GPU through effects/stereo.fx: matching
// cost planes (four disparities each), box aggregation, winner-takes-all for both views with
// sub-pixel refinement, the left-right check and hole filling. Every plane stays resident; the
// result is read back once.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/effect.h"
#include "runtime/image.h"
#include "runtime/texture.h"

namespace vision {

struct StereoOptions {
  int disparities = 64;      // 0 .. disparities - 1
  int radius = 4;            // box window (2 r + 1)^2
  float consistency = 1.0f;  // left-right check, pixels
  bool fill = true;          // false: rejected pixels stay -1
  bool right_view = false;   // also check and fill the right view's map (view synthesis wants it)
};

class StereoMatcher {
 public:
  // Loads `effects_dir`/stereo.fx for images of width x height; null and `error` on failure.
  static std::unique_ptr<StereoMatcher> create(rt::Renderer& renderer,
                                               const std::string& effects_dir, uint32_t width,
                                               uint32_t height, std::string& error);
  // The left image's disparities (one channel, pixels; -1 where rejected and not filled).
  std::string match(const rt::Image& left, const rt::Image& right, const StereoOptions& options,
                    rt::Image& disparity);
  // The same on a pair already on the GPU (say, the rectifier's targets): nothing uploaded,
  // nothing read back; the maps stay in disparity_texture().
  std::string match_resident(rt::Texture& left, rt::Texture& right, const StereoOptions& options);
  // The passes once more on the last pair, nothing read back (for timing).
  std::string rerun();

  rt::Effect& effect() { return *effect_; }
  // After match(): the final disparity map of view 0 (left) or 1 (right, with right_view) and
  // the view's uploaded image, resident for passes that follow (view synthesis).
  rt::Texture& disparity_texture(int view) {
    return *disparity_[view == 0 ? (options_.fill ? 3 : 2) : (options_.fill ? 5 : 4)];
  }
  rt::Texture& image_texture(int view) { return *inputs_[view]; }

 private:
  StereoMatcher() = default;
  std::string run();
  std::string draw(const char* technique, rt::Texture& target);
  std::string bind(const char* parameter, rt::Texture* texture);
  std::string configure(const StereoOptions& options);

  rt::Renderer* renderer_ = nullptr;
  std::unique_ptr<rt::Effect> effect_;
  uint32_t width_ = 0, height_ = 0;
  StereoOptions options_;
  // disparity_: 0/1 the left/right winners, 2 left checked, 3 left filled, 4/5 the right's.
  std::unique_ptr<rt::Texture> left_, right_, prepared_[2], scratch_[2], winner_[2], disparity_[6];
  std::vector<std::unique_ptr<rt::Texture>> planes_;
  rt::Texture* inputs_[2] = {nullptr, nullptr};  // left_ / right_, or a resident pair
};

// Area-averaged downscale (each output pixel the mean of the input pixels it covers), or
// bilinear upscale; what the stereo tools and tests resize real images with.
rt::Image resize_image(const rt::Image& image, uint32_t width, uint32_t height);

// Bad-pixel rates against a ground-truth disparity image (Middlebury: 0 = unknown) whose values
// times `gt_scale` are disparities of `disparity`'s size; GT pixels are taken at the nearest
// position. Pixels without an estimate (< 0) count as bad in bad1 / bad2.
struct DisparityQuality {
  double bad1 = 0, bad2 = 0;  // fractions of pixels with ground truth, error > 1 and > 2 px
  double mean_error = 0;      // of the estimated pixels
  double density = 0;         // fraction of GT pixels with an estimate (>= 0)
  double bad1_estimated = 0;  // error > 1 px among the estimated pixels only
  size_t pixels = 0;
};
DisparityQuality disparity_quality(const rt::Image& disparity, const rt::Image& gt,
                                   double gt_scale);

}  // namespace vision
