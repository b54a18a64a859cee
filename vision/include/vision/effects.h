// How the pipeline's parts load the thesis's effects and draw their techniques: an effect file
// from a folder with its #includes found beside it, and every pass of a technique drawn as a
// D3D9 screen quad. fx9 run's chains draw through draw_technique too.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "runtime/effect.h"
#include "runtime/renderer.h"
#include "runtime/texture.h"

namespace vision {

// `effects_dir`/`file` (the bundled effects: share/fx9/effects when installed), its #includes
// found beside it; null and `error` (the diagnostics) when it does not compile.
std::unique_ptr<rt::Effect> load_effect(rt::Renderer& renderer, const std::string& effects_dir,
                                        const std::string& file, std::string& error);

// Every pass of `technique` drawn as a D3D9 screen quad into the renderer's current target:
// "" or what failed.
std::string draw_technique(rt::Effect& effect, int32_t technique);

// The technique named `technique` drawn into `target` (render target 0, checked first); the
// error names the technique.
std::string draw_technique_into(rt::Renderer& renderer, rt::Effect& effect, const char* technique,
                                rt::Texture& target);

}  // namespace vision
