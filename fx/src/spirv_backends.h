// The two compiler stages behind the translator: glslang (HLSL -> SPIR-V) and SPIRV-Cross
// (SPIR-V -> GLSL 4.50 plus reflection). Neither needs a GL context.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fx/reflection.h"
#include "fx/validate.h"
#include "hlsl_emitter.h"

namespace fx {

// Compiles `source` with glslang's HLSL front end in DX9-compatible mode with legalization.
// Messages are mapped through source.map to the user's file; lines without an origin are
// reported against `fallback`.
std::optional<std::vector<uint32_t>> compile_hlsl_to_spirv(const StageSource& source, Stage stage,
                                                           bool validate, SourceLoc fallback,
                                                           Diagnostics& diags,
                                                           bool debug_lines = false);

// The compile itself, with nothing mapped yet: what a compiler process sends back.
struct RawCompile {
  bool parsed = false, linked = false;
  std::string shader_log, program_log, build_log, validation;
  std::vector<uint32_t> spirv;
};
// `debug_lines` keeps OpLine debug information (for TranslateOptions::annotate).
RawCompile compile_hlsl_raw(const std::string& text, const std::string& entry, Stage stage,
                            bool validate, bool debug_lines = false);
// Maps a raw compile's messages to the user's source; the SPIR-V when it succeeded.
std::optional<std::vector<uint32_t>> finish_hlsl_compile(RawCompile raw, const StageSource& source,
                                                         SourceLoc fallback, Diagnostics& diags);

// Builds glslang's HLSL built-in symbol tables for both stages (the expensive part of the first
// compile in a process, ~50 ms here). Done once before forking compiler children, so each child
// inherits them instead of rebuilding them.
void warm_up_hlsl_compiler();

// Compiles GLSL or GLSL ES text (dialect from its #version) with glslang's GLSL front end: ""
// when it is valid, else glslang's first error.
std::string check_glsl(const std::string& text, Stage stage);

struct GlslOutput {
  std::string glsl;
  StageReflection reflection;
  std::vector<uint32_t> spirv;  // what SPIRV-Cross read (for the other targets, fx/targets.h)
};

// Emits GLSL with the interface fx9's runtime expects: uniform block fx9_VSGlobals (binding 0)
// or fx9_PSGlobals (binding 1); samplers at `sampler_units`; vertex inputs a_<SEMANTIC>;
// varyings v_<SEMANTIC> without locations (linked by name); pixel outputs fx9_Color<n>.
// `line_directives`: #line lines where the SPIR-V carries OpLine (see annotate_lines).
std::optional<GlslOutput> spirv_to_glsl(
    std::vector<uint32_t> spirv, Stage stage,
    const std::vector<std::pair<std::string, uint32_t>>& sampler_units, SourceLoc at,
    Diagnostics& diags, bool line_directives = false);

// SPIRV-Cross's "#line N" lines as "// source: #F:L" comments through `origins` (the generated
// HLSL's line origins), a comment only where the origin changes; other lines unchanged.
std::string annotate_lines(const std::string& text, const std::vector<SourceLoc>& origins);

}  // namespace fx
