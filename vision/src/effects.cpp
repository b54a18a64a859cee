#include "vision/effects.h"

namespace vision {

std::unique_ptr<rt::Effect> load_effect(rt::Renderer& renderer, const std::string& effects_dir,
                                        const std::string& file, std::string& error) {
  fx::CompileOptions options;
  options.preprocess.include_dirs = {effects_dir};
  return rt::Effect::create_from_file(renderer, effects_dir + "/" + file, options, error);
}

std::string draw_technique(rt::Effect& effect, int32_t technique) {
  rt::Status s = effect.set_technique(technique);
  uint32_t passes = 0;
  if (s) s = effect.begin(&passes);
  for (uint32_t p = 0; s && p < passes; ++p) {
    s = effect.begin_pass(p);
    if (s) s = effect.draw_quad();
    if (s) s = effect.end_pass();
  }
  if (s) s = effect.end();
  return s ? "" : s.message;
}

std::string draw_technique_into(rt::Renderer& renderer, rt::Effect& effect, const char* technique,
                                rt::Texture& target) {
  std::string e = renderer.set_render_target(0, &target);
  if (e.empty()) e = renderer.check_framebuffer();
  if (e.empty()) e = draw_technique(effect, effect.technique_by_name(technique));
  return e.empty() ? "" : std::string(technique) + ": " + e;
}

}  // namespace vision
