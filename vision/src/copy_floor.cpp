#include "vision/copy_floor.h"

#include "vision/effects.h"

namespace vision {

namespace {

// A plain textured copy: the least any full-screen pass costs on this device.
const char* kCopyEffect = R"(
texture inputImage;
sampler s = sampler_state { Texture = <inputImage>; MinFilter = POINT; MagFilter = POINT;
                            AddressU = CLAMP; AddressV = CLAMP; };
float4 vs(float4 p : POSITION, inout float2 uv : TEXCOORD0) : POSITION { return p; }
float4 ps(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique Copy { pass P0 { VertexShader = compile vs_3_0 vs(); PixelShader = compile ps_3_0 ps(); } }
)";

}  // namespace

std::unique_ptr<CopyFloor> CopyFloor::create(rt::Renderer& renderer, uint32_t width,
                                             uint32_t height, std::string& error) {
  std::unique_ptr<CopyFloor> c(new CopyFloor);
  c->renderer_ = &renderer;
  c->effect_ = rt::Effect::create_from_memory(renderer, "copy.fx", kCopyEffect, {}, error);
  if (!c->effect_) {
    error = "copy.fx: " + error;
    return nullptr;
  }
  const rt::Device& device = renderer.device();
  for (auto& source : c->source_)
    source = std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D, rt::Format::A8R8G8B8,
                                           width, height);
  c->target_ = std::make_unique<rt::Texture>(device, rt::TextureType::Tex2D, rt::Format::A8R8G8B8,
                                             width, height);
  error.clear();
  return c;
}

std::string CopyFloor::upload(int image, const rt::Image& picture) {
  return source_[size_t(image)]->upload(picture);
}

std::string CopyFloor::render() {
  for (auto& source : source_) {
    rt::Status s =
        effect_->set_texture(effect_->parameter_by_name(rt::kNoHandle, "inputImage"), source.get());
    if (!s) return s.message;
    std::string e = draw_technique_into(*renderer_, *effect_, "Copy", *target_);
    if (!e.empty()) return e;
  }
  return "";
}

rt::Image CopyFloor::read_back() {
  renderer_->set_render_target(0, target_.get());
  return renderer_->read_target(0).with_channels(3);
}

}  // namespace vision
