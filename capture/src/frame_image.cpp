#include "capture/frame_image.h"

#include <cstring>

namespace capture {

rt::Image to_image(const Frame& f) {
  uint32_t channels = f.format == PixelFormat::RGB8 ? 3 : 1;
  rt::Image out(f.width, f.height, channels);
  size_t n = size_t(f.width) * f.height * channels;
  if (bytes_per_pixel(f.format) == 2) {
    for (size_t i = 0; i < n && 2 * i + 1 < f.data.size(); ++i) {
      uint16_t v;
      std::memcpy(&v, f.data.data() + 2 * i, 2);
      out.data[i] = float(v) / 65535.0f;
    }
  } else {
    for (size_t i = 0; i < n && i < f.data.size(); ++i) out.data[i] = float(f.data[i]) / 255.0f;
  }
  return out;
}

std::unique_ptr<Demosaicer> Demosaicer::create(rt::Renderer& renderer,
                                               const std::string& effects_dir,
                                               DemosaicMethod method, bool grey,
                                               std::string& error) {
  std::unique_ptr<Demosaicer> d(new Demosaicer);
  d->renderer_ = &renderer;
  d->grey_ = grey;
  d->technique_ = std::string("aLive_Bayer") +
                  (method == DemosaicMethod::Malvar ? "Malvar" : "Bilinear") + (grey ? "Grey" : "");
  fx::CompileOptions options;
  options.preprocess.include_dirs = {effects_dir};
  std::string errors;
  d->effect_ = rt::Effect::create_from_file(renderer, effects_dir + "/bayer.fx", options, errors);
  if (!d->effect_) {
    error = effects_dir + "/bayer.fx: " + errors;
    return nullptr;
  }
  return d;
}

std::string Demosaicer::run(const Frame& f) {
  int pattern = bayer_pattern(f.format);
  if (pattern < 0) return std::string(pixel_format_name(f.format)) + " frames need no demosaicing";
  if (f.width < 3 || f.height < 3) return "a Bayer frame under 3x3";
  rt::Format format = bytes_per_pixel(f.format) == 2 ? rt::Format::L16 : rt::Format::L8;
  const rt::Device& device = renderer_->device();
  if (!raw_ || raw_->width() != f.width || raw_->height() != f.height || raw_->format() != format) {
    raw_ = std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D, format, f.width, f.height);
    target_ = std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D,
                                            rt::Format::A32B32G32R32F, f.width, f.height);
  }
  std::string e = raw_->upload_raw(f.data.data(), f.data.size());
  if (!e.empty()) return e;
  rt::Effect& fx = *effect_;
  float size[2] = {float(f.width), float(f.height)};
  rt::Status s = fx.set_texture(fx.parameter_by_name(rt::kNoHandle, "inputImage"), raw_.get());
  if (s) s = fx.set_float_array(fx.parameter_by_name(rt::kNoHandle, "imageSize"), size, 2);
  if (s) s = fx.set_int(fx.parameter_by_name(rt::kNoHandle, "bayerPattern"), pattern);
  if (s) s = fx.set_technique(fx.technique_by_name(technique_));
  if (!s) return s.message;
  e = renderer_->set_render_target(0, target_.get());
  if (e.empty()) e = renderer_->check_framebuffer();
  if (!e.empty()) return e;
  uint32_t passes = 0;
  s = fx.begin(&passes);
  for (uint32_t p = 0; s && p < passes; ++p) {
    s = fx.begin_pass(p);
    if (s) s = fx.draw_quad();
    if (s) s = fx.end_pass();
  }
  rt::Status ended = fx.end();
  if (!s) return technique_ + ": " + s.message;
  return ended ? "" : technique_ + ": " + ended.message;
}

rt::Image Demosaicer::read_back() {
  renderer_->set_render_target(0, target_.get());
  return renderer_->read_target(0).with_channels(grey_ ? 1 : 3);
}

}  // namespace capture
