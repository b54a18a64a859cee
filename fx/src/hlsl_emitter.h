// Builds the plain HLSL that glslang compiles for one stage of one pass, with a map from every
// generated line back to the user's source.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fx/ast.h"
#include "fx/translator.h"
#include "fx/validate.h"

namespace fx {

// Where each generated line (and each token on it) came from.
struct LineMap {
  struct Line {
    SourceLoc origin;                                     // first token's location
    std::vector<std::pair<uint32_t, SourceLoc>> columns;  // generated column -> source location
    std::vector<std::string> spellings;                   // token text at each column entry
  };
  std::vector<Line> lines;  // lines[0] is generated line 1
  // Maps a generated line and an optional token spelling (glslang quotes the offending token)
  // to the best source location.
  SourceLoc locate(uint32_t line, const std::string& token) const;
};

struct StageSource {
  std::string text;
  LineMap map;
  std::string entry = "fx9_entry";
  std::set<std::string> samplers;  // effect samplers the stage declares
};

// One interface value of an entry point, flattened out of structs.
struct InterfaceLeaf {
  std::string path;  // how the wrapper reaches it: fx9_p0.color
  Type type;
  std::string semantic;  // normalized: TEXCOORD0, COLOR1, POSITION0, VPOS0, DEPTH0, ...
  std::vector<std::string> modifiers;
  SourceLoc loc;
  // A column of a column-major matrix: the elements it reads and writes (path is then the
  // matrix, type the column's vector type).
  std::vector<std::string> elements;
};

std::string normalize_semantic(const std::string& semantic);

struct StageRequest {
  Stage stage = Stage::Vertex;
  const Expr* compile = nullptr;  // null: generate a pass-through vertex stage
  Profile profile;
  SourceLoc pass_loc;
  // Vertex stage generated for a pass without one: the pixel stage's input semantics.
  std::vector<std::string> passthrough_semantics;
  // Pixel stage: the semantics the vertex stage writes (inputs outside it read zero).
  std::optional<std::set<std::string>> available_varyings;
  // Generated stages: the pass whose fixed-function states they follow (fixed_function.h);
  // required for a generated pixel stage.
  const Pass* pass = nullptr;
  const ValueLookup* values = nullptr;
  // Vertex stage without a shader: D3D9's transform and lighting, writing these semantics
  // (else pre-transformed vertices). Pixel stage: fed by that transform stage.
  bool fixed_function_transform = false;
  std::vector<std::string> fixed_function_outputs;
  // Pixel stage: a compiled vertex shader feeds it (rather than a generated vertex stage).
  bool after_vertex_shader = false;
  // Compiled pixel shader: D3D9 fogs its colour after it (vs/ps 1.x-2.x with FogEnable; `pass`
  // names the fog states).
  bool fog_after_shader = false;
  // Compiled pixel shader of a ShadeMode = FLAT pass: COLOR inputs are not interpolated.
  bool flat_colors = false;
};

std::optional<StageSource> emit_stage_hlsl(const Effect& effect, const StageRequest& request,
                                           const TranslateOptions& options, Diagnostics& diags);

// The interface of `fn` in one direction (inputs: in and inout parameters; outputs: return
// value, out and inout parameters), flattened by semantic.
bool entry_interface(const Effect& effect, const Function& fn, bool outputs,
                     std::vector<InterfaceLeaf>& leaves, Diagnostics& diags);

// The function a compile expression names (the definition).
const Function* compile_target(const Effect& effect, const Expr& compile);

}  // namespace fx
