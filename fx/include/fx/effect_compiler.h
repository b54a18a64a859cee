// The fx library's front door: source in, parsed effect and translated passes (or located
// diagnostics) out.
//
//   fx::CompileOptions options;
//   options.preprocess.include_dirs.push_back("shaders");
//   auto result = fx::compile_effect_file("blur.fx", options);
//   if (!result->ok()) std::cerr << result->format_diagnostics();
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fx/ast.h"
#include "fx/diagnostics.h"
#include "fx/preprocessor.h"
#include "fx/translator.h"

namespace fx {

struct CompileOptions {
  PreprocessOptions preprocess;
  TranslateOptions translate;
  bool translate_passes = true;          // false: parse and validate only
  std::optional<std::string> technique;  // translate only this technique (name)
  std::optional<std::string> pass;       // and only this pass (name)
  // A stand-alone shader (.hlsl, .vsh, .psh, as `fxc /T ps_3_0 /E main` compiles it): the file
  // holds no techniques; fx9 compiles `entry` with `profile` as the one pass of a technique
  // named "standalone" (the other stage is generated: a pass-through vertex stage, or the
  // fixed-function pixel stage, which with D3D9's default texture stages and no texture
  // outputs the diffuse colour, alpha 1: a stage without a texture reads opaque white). A
  // .vsh/.psh written in assembly needs none of this: it is recognised by its version line and
  // compiled as one pass.
  struct StandAlone {
    std::string profile, entry;
  };
  std::optional<StandAlone> standalone;
};

struct TechniqueResult {
  std::string name;
  bool valid = false;  // every pass translated (D3DX ValidateTechnique)
  std::vector<std::optional<PassProgram>> passes;
};

struct CompiledEffect {
  SourceManager sources;
  std::unique_ptr<Effect> effect;  // null only when the file could not be read
  Diagnostics diagnostics;
  std::vector<TechniqueResult> techniques;  // in file order (filtered by CompileOptions)

  bool ok() const { return effect && !diagnostics.has_errors(); }
  std::string format_diagnostics(bool caret_lines = true) const {
    return diagnostics.format(&sources, caret_lines);
  }
};

// Every translated pass as one text: a "// ==== technique T, pass P: vertex (profile fn)" header
// before each stage's GLSL (or the HLSL fx9 handed to glslang, with `hlsl`).
std::string format_listing(const CompiledEffect& result, bool hlsl = false);

// Both take compiled effects and shaders too (fx_2_0, D3D9 bytecode, XNA .xnb, FNA .fxb; see
// fx/binary.h), recognised by their magic: `text` may hold the file's bytes as they are.
std::unique_ptr<CompiledEffect> compile_effect_file(const std::string& path,
                                                    const CompileOptions& options);
std::unique_ptr<CompiledEffect> compile_effect_source(const std::string& name, std::string text,
                                                      const CompileOptions& options);

// A file of shaders without a technique (a video player's pixel shader, an fxc /T /E file) is
// taken as fxc compiles one by default: main() as a ps_3_0 pixel shader. The options that compile
// it so; none when `result` failed, has a technique or no main(), or `options` already ask for a
// stand-alone shader. fx9 run draws, and fx9 check checks, such files this way.
std::optional<CompileOptions> standalone_main_options(const CompiledEffect& result,
                                                      const CompileOptions& options);

// TranslateOptions::annotate's "// source: #F:L" comments with F spelled as the file's path.
std::string name_sources(const std::string& text, const SourceManager& sources);

}  // namespace fx
