#include "vision/stereo_matcher.h"

#include <algorithm>
#include <cmath>

#include "vision/effects.h"

namespace vision {

std::unique_ptr<StereoMatcher> StereoMatcher::create(rt::Renderer& renderer,
                                                     const std::string& effects_dir, uint32_t width,
                                                     uint32_t height, std::string& error) {
  std::unique_ptr<StereoMatcher> m(new StereoMatcher);
  m->renderer_ = &renderer;
  m->width_ = width, m->height_ = height;
  m->effect_ = load_effect(renderer, effects_dir, "stereo.fx", error);
  if (!m->effect_) return nullptr;
  const rt::Device& device = renderer.device();
  auto texture = [&](rt::Format f) {
    return std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D, f, width, height);
  };
  for (auto& t : m->scratch_) t = texture(rt::Format::A32B32G32R32F);
  for (auto& t : m->winner_) t = texture(rt::Format::A32B32G32R32F);
  for (auto& t : m->disparity_) t = texture(rt::Format::A32B32G32R32F);
  for (auto& t : m->prepared_) t = texture(rt::Format::A32B32G32R32F);
  m->left_ = texture(rt::Format::A32B32G32R32F);
  m->right_ = texture(rt::Format::A32B32G32R32F);
  return m;
}

std::string StereoMatcher::bind(const char* parameter, rt::Texture* texture) {
  rt::Status s =
      effect_->set_texture(effect_->parameter_by_name(rt::kNoHandle, parameter), texture);
  return s ? "" : std::string("stereo.fx: ") + parameter + ": " + s.message;
}

std::string StereoMatcher::draw(const char* technique, rt::Texture& target) {
  return draw_technique_into(*renderer_, *effect_, technique, target);
}

std::string StereoMatcher::configure(const StereoOptions& o) {
  if (o.disparities < 1 || uint32_t(o.disparities) >= width_)
    return "disparities must lie in 1.." + std::to_string(width_ - 1) + " (the image is " +
           std::to_string(width_) + " pixels wide), got " + std::to_string(o.disparities);
  if (o.radius < 0 || o.radius > 16) return "the aggregation radius must lie in 0..16";
  options_ = o;
  size_t planes = size_t(o.disparities + 3) / 4;
  while (planes_.size() < planes)
    planes_.push_back(std::make_unique<rt::Texture>(renderer_->device(), rt::TextureType::Tex2D,
                                                    rt::Format::A32B32G32R32F, width_, height_));
  rt::Effect& fx = *effect_;
  auto param = [&](const char* n) { return fx.parameter_by_name(rt::kNoHandle, n); };
  const float size[2] = {float(width_), float(height_)},
              texel[2] = {1.0f / size[0], 1.0f / size[1]};
  rt::Status s = fx.set_float_array(param("imageSize"), size, 2);
  if (s) s = fx.set_float_array(param("texelSize"), texel, 2);
  if (s) s = fx.set_float(param("disparityCount"), float(o.disparities));
  if (s) s = fx.set_int(param("aggregationRadius"), o.radius);
  if (s) s = fx.set_float(param("consistency"), o.consistency);
  if (s) s = fx.set_int(param("holeSearch"), int(width_));
  return s ? "" : "stereo.fx: " + s.message;
}

std::string StereoMatcher::match(const rt::Image& left, const rt::Image& right,
                                 const StereoOptions& o, rt::Image& disparity) {
  if (left.width != width_ || left.height != height_ || right.width != width_ ||
      right.height != height_)
    return "the matcher was made for " + std::to_string(width_) + "x" + std::to_string(height_) +
           " images";
  std::string e = configure(o);
  if (e.empty()) e = left_->upload(left.with_channels(4));
  if (e.empty()) e = right_->upload(right.with_channels(4));
  if (!e.empty()) return e;
  inputs_[0] = left_.get(), inputs_[1] = right_.get();
  e = run();
  if (!e.empty()) return e;
  renderer_->set_render_target(0, &disparity_texture(0));
  disparity = renderer_->read_target(0).with_channels(4);
  rt::Image one(width_, height_, 1);
  for (size_t i = 0; i < one.data.size(); ++i) one.data[i] = disparity.data[4 * i];
  disparity = std::move(one);
  return "";
}

std::string StereoMatcher::match_resident(rt::Texture& left, rt::Texture& right, const StereoOptions& o) {
  if (left.width() != width_ || left.height() != height_ || right.width() != width_ ||
      right.height() != height_)
    return "the matcher was made for " + std::to_string(width_) + "x" + std::to_string(height_) +
           " images";
  std::string e = configure(o);
  if (!e.empty()) return e;
  inputs_[0] = &left, inputs_[1] = &right;
  return run();
}

std::string StereoMatcher::rerun() {
  return planes_.empty() ? "nothing matched yet" : run();
}

std::string StereoMatcher::run() {
  rt::Effect& fx = *effect_;
  rt::Handle base = fx.parameter_by_name(rt::kNoHandle, "disparityBase");
  const size_t planes = size_t(options_.disparities + 3) / 4;
  // Each view once into colour + gradient.
  std::string e = bind("inputImage", inputs_[1]);
  if (e.empty()) e = draw("aLive_PrepareView", *prepared_[1]);
  if (e.empty()) e = bind("inputImage", inputs_[0]);
  if (e.empty()) e = draw("aLive_PrepareView", *prepared_[0]);
  if (e.empty()) e = bind("leftImage", prepared_[0].get());
  if (e.empty()) e = bind("rightImage", prepared_[1].get());
  // Cost planes: cost -> box H -> box V, four disparities a plane.
  for (size_t p = 0; p < planes && e.empty(); ++p) {
    if (!fx.set_float(base, float(4 * p))) return "stereo.fx: disparityBase";
    e = draw("aLive_MatchingCost", *scratch_[0]);
    if (e.empty()) e = bind("costPlanes", scratch_[0].get());
    if (e.empty()) e = draw("aLive_AggregateH", *scratch_[1]);
    if (e.empty()) e = bind("costPlanes", scratch_[1].get());
    if (e.empty()) e = draw("aLive_AggregateV", *planes_[p]);
  }
  // Winner-takes-all for each view, a plane a pass into alternating winner textures.
  const char* winners[2] = {"aLive_WinnerLeft", "aLive_WinnerRight"};
  for (int view = 0; view < 2 && e.empty(); ++view) {
    size_t w = 0;
    for (size_t p = 0; p < planes && e.empty(); ++p, w ^= 1) {
      if (!fx.set_float(base, float(4 * p))) return "stereo.fx: disparityBase";
      e = bind("costPlanes", planes_[p].get());
      if (e.empty()) e = bind("previousPlanes", planes_[p ? p - 1 : 0].get());
      if (e.empty()) e = bind("winnerImage", winner_[w ^ 1].get());
      if (e.empty()) e = draw(winners[view], *winner_[w]);
    }
    if (e.empty()) e = bind("winnerImage", winner_[w ^ 1].get());
    if (e.empty()) e = draw("aLive_Refine", *disparity_[view]);
  }
  if (e.empty()) e = bind("leftDisparity", disparity_[0].get());
  if (e.empty()) e = bind("rightDisparity", disparity_[1].get());
  if (e.empty()) e = draw("aLive_ConsistencyCheck", *disparity_[2]);
  if (e.empty() && options_.right_view) e = draw("aLive_ConsistencyCheckRight", *disparity_[4]);
  // Filling reads its map as leftDisparity, whichever view it is.
  for (int view = 0; view < (options_.right_view ? 2 : 1) && e.empty() && options_.fill; ++view) {
    e = bind("leftDisparity", disparity_[view ? 4 : 2].get());
    if (e.empty()) e = draw("aLive_FillHoles", *disparity_[view ? 5 : 3]);
  }
  return e;
}

rt::Image resize_image(const rt::Image& image, uint32_t width, uint32_t height) {
  rt::Image out(width, height, image.channels);
  const double sx = double(image.width) / width, sy = double(image.height) / height;
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x)
      for (uint32_t c = 0; c < image.channels; ++c) {
        if (sx >= 1 && sy >= 1) {
          // The covered input area, with partial pixels at its edges weighted by coverage.
          double x0 = x * sx, x1 = x0 + sx, y0 = y * sy, y1 = y0 + sy, sum = 0, weight = 0;
          for (uint32_t iy = uint32_t(y0);
               iy < std::min<uint32_t>(image.height, uint32_t(std::ceil(y1))); ++iy)
            for (uint32_t ix = uint32_t(x0);
                 ix < std::min<uint32_t>(image.width, uint32_t(std::ceil(x1))); ++ix) {
              double w = (std::min(x1, ix + 1.0) - std::max(x0, double(ix))) *
                         (std::min(y1, iy + 1.0) - std::max(y0, double(iy)));
              sum += w * image.at(ix, iy, c), weight += w;
            }
          out.at(x, y, c) = float(sum / weight);
        } else {
          double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, image.width - 1.0);
          double fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, image.height - 1.0);
          uint32_t x0 = uint32_t(fx), y0 = uint32_t(fy);
          uint32_t x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
          double ax = fx - x0, ay = fy - y0;
          out.at(x, y, c) =
              float((1 - ay) * ((1 - ax) * image.at(x0, y0, c) + ax * image.at(x1, y0, c)) +
                    ay * ((1 - ax) * image.at(x0, y1, c) + ax * image.at(x1, y1, c)));
        }
      }
  return out;
}

DisparityQuality disparity_quality(const rt::Image& disparity, const rt::Image& gt,
                                   double gt_scale) {
  DisparityQuality q;
  const double sx = double(gt.width) / disparity.width, sy = double(gt.height) / disparity.height;
  for (uint32_t y = 0; y < disparity.height; ++y)
    for (uint32_t x = 0; x < disparity.width; ++x) {
      uint32_t gx = std::min(gt.width - 1, uint32_t((x + 0.5) * sx));
      uint32_t gy = std::min(gt.height - 1, uint32_t((y + 0.5) * sy));
      double truth = gt.at(gx, gy, 0);
      if (truth <= 0) continue;
      double d = disparity.at(x, y, 0);
      ++q.pixels;
      if (d < 0) {  // no estimate counts as bad
        q.bad1 += 1, q.bad2 += 1;
        continue;
      }
      double error = std::abs(d - truth * gt_scale);
      q.bad1 += error > 1, q.bad2 += error > 2, q.bad1_estimated += error > 1,
          q.mean_error += error;
      q.density += 1;
    }
  if (q.density > 0) q.bad1_estimated /= q.density, q.mean_error /= q.density;
  if (q.pixels)
    q.bad1 /= double(q.pixels), q.bad2 /= double(q.pixels), q.density /= double(q.pixels);
  return q;
}

}  // namespace vision
