// Translation of one effect pass into a GLSL 4.50 program:
//   effect AST -> per-stage HLSL (effect syntax removed, a wrapper entry point binding the
//   compile arguments, varyings flattened and named by semantic) -> glslang (HLSL front end,
//   DX9-compatible mode, legalization) -> SPIR-V (validated) -> SPIRV-Cross -> GLSL + reflection.
// Errors glslang reports land on the user's .fx line; generated lines map to the `compile`.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fx/ast.h"
#include "fx/diagnostics.h"
#include "fx/reflection.h"
#include "fx/validate.h"

namespace fx {

// D3D9 behaviour the translator reproduces, each switchable for porters who want raw output.
struct TranslateOptions {
  // Moves the vertex position by half a pixel so GL's pixel centres fall where D3D9's do
  // (reads fx9_RenderTargetSize = (W, H, 1/W, 1/H); zero leaves positions untouched).
  bool d3d9_pixel_offset = true;
  // vs_1_x and vs_2_x saturate COLOR outputs.
  bool saturate_vs_colors = true;
  // Pixel shaders carry the alpha test (fx9_AlphaTest = (func, ref, 0, 0); func 0 = off).
  bool alpha_test = true;
  // Run the SPIRV-Tools validator on every module (glslang sometimes writes invalid SPIR-V).
  bool validate_spirv = true;
  // Use the in-process cache of compiled stages.
  bool use_cache = true;
  // Comments in the output naming the .fx file and line each block of statements came from
  // ("// source: #F:L", F a file of the effect's SourceManager: name_sources() spells it out),
  // from glslang's OpLine debug information.
  bool annotate = false;
  // Also keep compiled stages in this folder across processes (empty: in-process only). Keyed
  // by the exact HLSL glslang sees, so a changed include or define is a miss.
  std::string disk_cache_dir;
  // Run glslang in a separate compiler process: glslang crashes on some malformed HLSL (a
  // null dereference on `tex2D(s, uv) ++ + 1`, found by the fuzzer), and a crash there must
  // become a located error, not take the host down. The process is forked once and reused.
  bool isolate_compiler = true;
  // Stop after the HLSL emitter: each stage's `hlsl` is filled, glslang and SPIRV-Cross never
  // run (no GLSL, no reflection). For fuzzing the front end and for HLSL goldens.
  bool hlsl_only = false;
  // Values of parameters that select shader-array elements (VertexShader = (vs[i])); when it
  // returns nullopt, the parameter's initializer is used.
  std::function<std::optional<double>(const std::string& name)> parameter_value;
};

struct StageProgram {
  Stage stage = Stage::Vertex;
  std::string profile;   // "vs_3_0"; "generated" for a vertex stage fx9 wrote itself
  std::string function;  // the HLSL function compiled
  std::string hlsl;      // what glslang compiled (for debugging)
  std::string glsl;      // GLSL 4.50 core
  StageReflection reflection;
  // The legalized Vulkan 1.0 SPIR-V glslang made of `hlsl`, which the other targets are
  // cross-compiled from (fx/targets.h); empty when the stage came from the cache.
  std::vector<uint32_t> spirv;
  // With TranslateOptions::annotate: where each line of `hlsl` came from (index 0 is line 1),
  // for the other targets' annotations.
  std::vector<SourceLoc> hlsl_origins;
  bool from_cache = false;
};

struct PassProgram {
  std::string technique, pass;
  StageProgram vertex, pixel;
  bool generated_vertex = false;  // the pass had no vertex shader (pre-transformed quads)
  bool generated_pixel = false;   // the pass had no pixel shader (fixed-function texture stages)
  // The generated vertex stage is D3D9's transform and lighting (object-space vertices), not
  // the pre-transformed pass-through.
  bool fixed_function_transform = false;
};

// Translates pass `pass_index` of technique `technique_index`. The effect must have passed
// validate_effect. Returns nullopt with diagnostics on failure.
std::optional<PassProgram> translate_pass(const Effect& effect, size_t technique_index,
                                          size_t pass_index, const TranslateOptions& options,
                                          Diagnostics& diags);

// Statistics of the process-wide stage cache.
struct CacheStats {
  size_t hits = 0, misses = 0, entries = 0;  // misses: stages compiled
  size_t disk_hits = 0, disk_writes = 0;
};
CacheStats translation_cache_stats();
// Also drops the per-process caches of decompiled binaries and of the parsed code generated for
// asm blocks, so that the next load is as cold as the first.
void clear_translation_cache();

}  // namespace fx
