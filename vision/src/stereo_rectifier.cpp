#include "vision/stereo_rectifier.h"

#include "vision/effects.h"

namespace vision {

namespace {

const hostmath::CameraCalibration& camera_of(const hostmath::StereoCalibrationFile& c, int camera) {
  return camera == 0 ? c.stereo.first : c.stereo.second;
}

hostmath::Mat3 rectified_to_original(const hostmath::StereoCalibrationFile& c, int camera) {
  return camera == 0 ? c.rectification.rectified_to_original1()
                     : c.rectification.rectified_to_original2();
}

}  // namespace

const char* rectify_mode_name(RectifyMode mode) {
  switch (mode) {
    case RectifyMode::Fused:
      return "fused";
    case RectifyMode::TwoPass:
      return "two-pass";
    case RectifyMode::Map:
      return "map";
  }
  return "?";
}

rt::Image backward_map(const hostmath::StereoCalibrationFile& calibration, int camera) {
  const auto& cam = camera_of(calibration, camera);
  hostmath::Mat3 H = rectified_to_original(calibration, camera);
  rt::Image map(uint32_t(cam.size.width), uint32_t(cam.size.height), 2);
  for (uint32_t y = 0; y < map.height; ++y)
    for (uint32_t x = 0; x < map.width; ++x) {
      hostmath::Vec2 raw =
          hostmath::rectified_to_raw_pixel(H, cam.K, cam.distortion, hostmath::Vec2(x, y));
      map.at(x, y, 0) = float(raw.x());
      map.at(x, y, 1) = float(raw.y());
    }
  return map;
}

std::unique_ptr<StereoRectifier> StereoRectifier::create(
    rt::Renderer& renderer, const std::string& effects_dir,
    const hostmath::StereoCalibrationFile& calibration, RectifyMode mode, std::string& error) {
  std::unique_ptr<StereoRectifier> r(new StereoRectifier);
  r->renderer_ = &renderer;
  r->mode_ = mode;
  r->calibration_ = calibration;
  r->width_ = uint32_t(calibration.stereo.first.size.width);
  r->height_ = uint32_t(calibration.stereo.first.size.height);
  r->effect_ = load_effect(renderer, effects_dir, "rectify.fx", error);
  if (!r->effect_) return nullptr;
  const rt::Device& device = renderer.device();
  for (int k = 0; k < 2; ++k) {
    r->target_[k] = std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D,
                                                  rt::Format::A8R8G8B8, r->width_, r->height_);
    if (mode == RectifyMode::Map) {
      r->map_[k] = std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D,
                                                 rt::Format::G32R32F, r->width_, r->height_);
      error = r->map_[k]->upload(backward_map(calibration, k));
      if (!error.empty()) return nullptr;
    }
  }
  if (mode == RectifyMode::TwoPass)
    r->intermediate_ = std::make_unique<rt::Texture>(
        device, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, r->width_, r->height_);
  error.clear();
  return r;
}

std::string StereoRectifier::upload(int camera, const rt::Image& raw) {
  auto& tex = raw_[size_t(camera)];
  if (!tex || tex->width() != raw.width || tex->height() != raw.height)
    tex = std::make_unique<rt::Texture>(renderer_->device(), rt::TextureType::Tex2D,
                                        rt::Format::A8R8G8B8, raw.width, raw.height);
  return tex->upload(raw);
}

std::string StereoRectifier::set_camera(int camera) {
  rt::Effect& fx = *effect_;
  auto param = [&](const char* n) { return fx.parameter_by_name(rt::kNoHandle, n); };
  const auto& cam = camera_of(calibration_, camera);
  // HLSL's row-vector float3x3 holds the transpose of the column-vector homography.
  hostmath::Mat3 m = rectified_to_original(calibration_, camera).transpose();
  float h[9];
  for (int i = 0; i < 9; ++i) h[i] = float(m(i / 3, i % 3));
  const float size[2] = {float(width_), float(height_)};
  const float K[4] = {float(cam.K(0, 0)), float(cam.K(1, 1)), float(cam.K(0, 2)),
                      float(cam.K(1, 2))};
  const float k[3] = {float(cam.distortion.k1), float(cam.distortion.k2), float(cam.distortion.k3)};
  const float p[2] = {float(cam.distortion.p1), float(cam.distortion.p2)};
  rt::Status s = fx.set_float_array(param("imageSize"), size, 2);
  if (s) s = fx.set_float_array(param("rectifiedToOriginal"), h, 9);
  if (s) s = fx.set_float_array(param("cameraIntrinsics"), K, 4);
  if (s) s = fx.set_float_array(param("radialDistortion"), k, 3);
  if (s) s = fx.set_float_array(param("tangentialDistortion"), p, 2);
  if (s && mode_ == RectifyMode::Map)
    s = fx.set_texture(param("backwardMap"), map_[size_t(camera)].get());
  return s ? "" : "rectify.fx: " + s.message;
}

std::string StereoRectifier::render(int camera) {
  if (!raw_[size_t(camera)]) return "no image uploaded for camera " + std::to_string(camera);
  std::string e = set_camera(camera);
  if (!e.empty()) return e;
  rt::Effect& fx = *effect_;
  rt::Handle input = fx.parameter_by_name(rt::kNoHandle, "inputImage");
  // (technique, source, target) per pass of the chosen way.
  struct Step {
    const char* technique;
    rt::Texture* source;
    rt::Texture* target;
  };
  rt::Texture* raw = raw_[size_t(camera)].get();
  rt::Texture* out = target_[size_t(camera)].get();
  std::vector<Step> steps;
  switch (mode_) {
    case RectifyMode::Fused:
      steps = {{"aLive_UndistortRectify", raw, out}};
      break;
    case RectifyMode::Map:
      steps = {{"aLive_MapRectify", raw, out}};
      break;
    case RectifyMode::TwoPass:
      steps = {{"aLive_DistortionCorrection", raw, intermediate_.get()},
               {"aLive_Rectification", intermediate_.get(), out}};
      break;
  }
  for (const Step& step : steps) {
    rt::Status s = fx.set_texture(input, step.source);
    if (!s) return s.message;
    e = draw_technique_into(*renderer_, fx, step.technique, *step.target);
    if (!e.empty()) return e;
  }
  return "";
}

rt::Image StereoRectifier::read_back(int camera) {
  renderer_->set_render_target(0, target_[size_t(camera)].get());
  return renderer_->read_target(0).with_channels(3);
}

}  // namespace vision
