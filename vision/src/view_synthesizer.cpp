#include "vision/view_synthesizer.h"

#include <cmath>
#include <limits>

#include "vision/effects.h"

namespace vision {

std::unique_ptr<ViewSynthesizer> ViewSynthesizer::create(rt::Renderer& renderer,
                                                         const std::string& effects_dir,
                                                         uint32_t width, uint32_t height,
                                                         std::string& error) {
  std::unique_ptr<ViewSynthesizer> s(new ViewSynthesizer);
  s->renderer_ = &renderer;
  s->width_ = width, s->height_ = height;
  s->effect_ = load_effect(renderer, effects_dir, "synthesis.fx", error);
  if (!s->effect_) return nullptr;
  const rt::Device& device = renderer.device();
  s->warped_ = std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D,
                                             rt::Format::A32B32G32R32F, width, height);
  s->view_ = std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D, rt::Format::A8R8G8B8,
                                           width, height);
  return s;
}

std::string ViewSynthesizer::render(StereoMatcher& m, int disparities, const SynthesisOptions& o) {
  if (!(o.alpha >= 0 && o.alpha <= 1)) return "the view position (alpha) must lie in 0..1";
  if (!o.use_left && !o.use_right) return "the view needs at least one camera";
  rt::Effect& fx = *effect_;
  auto param = [&](const char* n) { return fx.parameter_by_name(rt::kNoHandle, n); };
  const float size[2] = {float(width_), float(height_)},
              texel[2] = {1.0f / size[0], 1.0f / size[1]};
  rt::Status s = fx.set_float_array(param("imageSize"), size, 2);
  if (s) s = fx.set_float_array(param("texelSize"), texel, 2);
  if (s) s = fx.set_float(param("viewPosition"), o.alpha);
  if (s) s = fx.set_int(param("disparityCount"), disparities);
  if (s) s = fx.set_float(param("blendTolerance"), o.blend_tolerance);
  if (s) s = fx.set_bool(param("useLeft"), o.use_left);
  if (s) s = fx.set_bool(param("useRight"), o.use_right);
  if (s) s = fx.set_int(param("holeSearch"), int(width_));
  if (s) s = fx.set_texture(param("leftImage"), &m.image_texture(0));
  if (s) s = fx.set_texture(param("rightImage"), &m.image_texture(1));
  if (s) s = fx.set_texture(param("leftDisparity"), &m.disparity_texture(0));
  if (s) s = fx.set_texture(param("rightDisparity"), &m.disparity_texture(1));
  if (s) s = fx.set_texture(param("warpedView"), warped_.get());
  if (!s) return "synthesis.fx: " + s.message;
  for (auto [technique, target] : {std::pair{"aLive_WarpAndBlend", warped_.get()},
                                   std::pair{"aLive_FillViewHoles", view_.get()}}) {
    std::string e = renderer_->set_render_target(0, target);
    if (e.empty()) e = renderer_->check_framebuffer();
    if (e.empty()) e = draw_technique(fx, fx.technique_by_name(technique));
    if (!e.empty()) return std::string(technique) + ": " + e;
  }
  return "";
}

rt::Image ViewSynthesizer::read_back() {
  renderer_->set_render_target(0, view_.get());
  return renderer_->read_target(0).with_channels(3);
}

double psnr(const rt::Image& a, const rt::Image& b, uint32_t border) {
  rt::Image x = a.with_channels(3), y = b.with_channels(3);
  double sum = 0;
  size_t n = 0;
  for (uint32_t r = 0; r < x.height; ++r)
    for (uint32_t c = border; c + border < x.width; ++c)
      for (uint32_t k = 0; k < 3; ++k, ++n) {
        double d = double(x.at(c, r, k)) - double(y.at(c, r, k));
        sum += d * d;
      }
  if (n == 0 || sum == 0) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(1.0 / (sum / double(n)));
}

}  // namespace vision
