// Other targets than the runtime's GLSL 4.50: a translated stage's SPIR-V cross-compiled by
// SPIRV-Cross to GLSL 3.30, GLSL ES 3.00 / 1.00 (WebGL 2 / 1), MSL and HLSL (Shader Model 5),
// or handed out as Vulkan 1.0 SPIR-V. The D3D9 conventions fx9's runtime gets from
// glClipControl are emitted into the vertex stage where a target lacks it (y flipped, z mapped
// from [0, w] to [-w, w]); what the host must still provide is listed with each output.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fx/translator.h"

namespace fx {

enum class Target { Glsl450, Glsl330, Es300, Es100, Spirv, Msl, Hlsl };

// "glsl450", "glsl330", "es300", "es100", "spirv", "msl", "hlsl".
bool parse_target(const std::string& name, Target& target);
const char* target_name(Target target);
// Every target's name, for usage lines.
std::string target_names();

struct TargetStage {
  std::string text;              // the source (every target but Spirv)
  std::vector<uint32_t> binary;  // Target::Spirv: the module
  std::string extension;         // a file name's ending: ".vert", ".frag.es100", ".metal", ...
  // What a host running this stage must still do for D3D9's behaviour, one line each.
  std::vector<std::string> host_conventions;
};

// Cross-compiles `stage` (which must hold SPIR-V: translate with the cache off) for `target`.
// nullopt and `error` says why, e.g. a feature GLSL ES 1.00 cannot express.
std::optional<TargetStage> cross_compile(const StageProgram& stage, Target target,
                                         std::string& error);

}  // namespace fx
