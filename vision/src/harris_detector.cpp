#include "vision/harris_detector.h"

#include <algorithm>

#include "hostmath/matching.h"
#include "vision/effects.h"

namespace vision {

std::unique_ptr<HarrisDetector> HarrisDetector::create(rt::Renderer& renderer,
                                                       const std::string& effects_dir,
                                                       std::string& error) {
  std::unique_ptr<HarrisDetector> d(new HarrisDetector);
  d->renderer_ = &renderer;
  d->effect_ = load_effect(renderer, effects_dir, "harris_pipeline.fx", error);
  return d->effect_ ? std::move(d) : nullptr;
}

std::string HarrisDetector::detect(const rt::Image& image, const HarrisOptions& o,
                                   std::vector<Corner>& out) {
  const uint32_t width = o.width ? o.width : image.width,
                 height = o.height ? o.height : image.height;
  rt::Effect& fx = *effect_;
  auto param = [&](const char* n) { return fx.parameter_by_name(rt::kNoHandle, n); };
  // The effects' sizes default to the thesis's 450x375: set them for this one.
  const float texel[2] = {1.0f / float(width), 1.0f / float(height)};
  const float size[2] = {float(width), float(height)};
  rt::Status s = fx.set_float_array(param("texelSize"), texel, 2);
  if (s) s = fx.set_float_array(param("imageSize"), size, 2);
  if (s) s = fx.set_float(param("horConv_horTexelStride"), texel[0]);
  if (s) s = fx.set_float(param("verConv_verTexelStride"), texel[1]);
  if (s) s = fx.set_float(param("harrisK"), o.k);
  if (s) s = fx.set_float(param("cornerThreshold"), o.threshold);
  if (s) s = fx.set_float(param("nmsRadius"), o.radius);
  if (s) s = fx.set_bool(param("nmsCircle"), o.circle);
  if (!s) return "harris_pipeline.fx: " + s.message;
  const rt::Device& device = renderer_->device();
  source_ = std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F,
                                          image.width, image.height);
  std::string e = source_->upload(image.with_channels(4));
  if (!e.empty()) return e;
  targets_ = std::make_unique<rt::PingPong>(device, rt::Format::A32B32G32R32F, width, height);
  const bool paired = o.bilinear_gaussian;
  steps_ = {"aLive_GreyConversion",
            "aLive_PrewittProducts",
            paired ? "aLive_HorizontalConvolutionBilinear" : "aLive_HorizontalConvolution",
            paired ? "aLive_VerticalConvolutionBilinear" : "aLive_VerticalConvolution",
            "aLive_Cornerness",
            "aLive_CornerSelection"};
  e = run(true);
  if (!e.empty()) return e;

  double sx = double(image.width) / width, sy = double(image.height) / height;
  out.clear();
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      if (selected_.at(x, y, 0) < 0.5f) continue;
      double c = response_.at(x, y, 0), dx = 0, dy = 0;
      if (o.subpixel && x > 0 && y > 0 && x + 1 < width && y + 1 < height) {
        dx = hostmath::parabola_peak(response_.at(x - 1, y, 0), c, response_.at(x + 1, y, 0));
        dy = hostmath::parabola_peak(response_.at(x, y - 1, 0), c, response_.at(x, y + 1, 0));
      }
      out.push_back({(x + 0.5 + dx) * sx - 0.5, (y + 0.5 + dy) * sy - 0.5, c});
    }
  std::sort(out.begin(), out.end(),
            [](const Corner& l, const Corner& r) { return l.response > r.response; });
  return "";
}

std::string HarrisDetector::rerun() {
  return targets_ ? run(false) : "no image detected yet";
}

std::string HarrisDetector::run(bool read_back) {
  rt::Effect& fx = *effect_;
  rt::Handle chain = fx.parameter_by_name(rt::kNoHandle, "inputImage");
  for (size_t i = 0; i < steps_.size(); ++i) {
    rt::Handle technique = fx.technique_by_name(steps_[i]);
    if (technique == rt::kNoHandle) return "harris_pipeline.fx has no technique " + steps_[i];
    if (i > 0) targets_->swap();
    rt::Status st = fx.set_texture(chain, i == 0 ? source_.get() : &targets_->read());
    if (!st) return st.message;
    std::string e = targets_->bind(*renderer_);
    if (!e.empty()) return e;
    renderer_->clear(rt::kClearTarget, 0, 1.0f, 0);
    e = draw_technique(fx, technique);
    if (!e.empty()) return steps_[i] + ": " + e;
    // The cornerness (the step before the selection) and the selection are read back.
    if (read_back && i + 2 == steps_.size()) response_ = renderer_->read_target(0);
  }
  if (read_back) selected_ = renderer_->read_target(0);
  return "";
}

}  // namespace vision
