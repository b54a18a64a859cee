// Runs the thesis's grey conversion (effects/grey.fx, as installed) on a small generated image
// through fx9 on its own headless OSMesa context, and prints what it computed next to the
// formula, with a D3DX matrix from hostmath for good measure. Exit code 0 when they agree.
#include <cmath>
#include <cstdio>

#include "hostmath/d3dx.h"
#include "runtime/effect.h"

int main() {
  std::string error;
  auto device = rt::create_device(rt::DeviceKind::OSMesa, error);
  if (!device) return std::fprintf(stderr, "no device: %s\n", error.c_str()), 1;
  rt::Renderer renderer(*device);
  fx::CompileOptions options;
  options.preprocess.include_dirs = {EFFECTS_DIR};
  auto fx = rt::Effect::create_from_file(renderer, EFFECTS_DIR "/grey.fx", options, error);
  if (!fx) return std::fprintf(stderr, "%s\n", error.c_str()), 1;

  rt::Image image(8, 4, 4);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 8; ++x)
      for (uint32_t c = 0; c < 3; ++c) image.at(x, y, c) = float((x + 2 * y + c) % 5) / 4.0f;
  rt::Texture input(*device, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, 8, 4);
  rt::Texture output(*device, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, 8, 4);
  if (!(error = input.upload(image)).empty()) return std::fprintf(stderr, "%s\n", error.c_str()), 1;

  // Every call says whether it worked, as ID3DXEffect's HRESULTs do.
  auto failed = [](const rt::Status& s) {
    if (!s) std::fprintf(stderr, "%s\n", s.message.c_str());
    return !s;
  };
  if (failed(fx->set_texture(fx->parameter_by_name(rt::kNoHandle, "inputImage"), &input)) ||
      failed(fx->set_technique(fx->technique_by_name("aLive_GreyConversion"))))
    return 1;
  if (!(error = renderer.set_render_target(0, &output)).empty()) return 1;
  uint32_t passes = 0;
  if (failed(fx->begin(&passes))) return 1;
  for (uint32_t p = 0; p < passes; ++p)
    if (failed(fx->begin_pass(p)) || failed(fx->draw_quad()) || failed(fx->end_pass())) return 1;
  if (failed(fx->end())) return 1;

  rt::Image grey = output.download();
  const float r = image.at(3, 1, 0), g = image.at(3, 1, 1), b = image.at(3, 1, 2);
  const float expected = 0.299f * r + 0.587f * g + 0.114f * b;
  std::printf("%s\npixel (3, 1): fx9 %.4f, formula %.4f\n", device->description().c_str(),
              grey.at(3, 1, 0), expected);
  hostmath::Matrix m =
      hostmath::MatrixMultiply(hostmath::MatrixIdentity(), hostmath::MatrixIdentity());
  std::printf("D3DXMatrixMultiply(I, I)._44 = %g\n", double(m(3, 3)));
  return std::abs(grey.at(3, 1, 0) - expected) < 1e-3f ? 0 : 1;
}
