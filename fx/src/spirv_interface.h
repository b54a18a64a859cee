// The interface fx9 gives every cross-compiled stage, whatever SPIRV-Cross backend emits it:
// uniform block fx9_VSGlobals (binding 0) / fx9_PSGlobals (binding 1), samplers at their units,
// vertex inputs a_<SEMANTIC>, varyings v_<SEMANTIC> (linked by name), pixel outputs fx9_Color<n>.
#pragma once

#include <spirv_cross/spirv_glsl.hpp>

#include <string>
#include <utility>
#include <vector>

#include "fx/reflection.h"
#include "fx/validate.h"

namespace fx {

// Renames and rebinds `c`'s resources to that interface; returns their reflection. GLSL links
// varyings by name; targets that link by location (MSL, HLSL, Vulkan) get `located_varyings`:
// each varying at varying_location(semantic), the same in both stages.
StageReflection prepare_fx9_interface(
    spirv_cross::CompilerGLSL& c, Stage stage,
    const std::vector<std::pair<std::string, uint32_t>>& sampler_units,
    bool located_varyings = false);
// TEXCOORDn -> n, COLORn -> 16 + n, FOG, PSIZE, NORMALn, ... -> 20 and up (< 64).
uint32_t varying_location(const std::string& semantic);

}  // namespace fx
