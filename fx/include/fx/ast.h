// The effect AST: a plain data model of everything a D3D9 .fx file declares. It holds no GL
// names and no compiled code. HLSL code (structs, functions, static globals) is kept as token
// ranges into Effect::tokens, so the translator can re-emit exactly what the user wrote.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fx/diagnostics.h"
#include "fx/token.h"

namespace fx {

struct TokenRange {
  uint32_t begin = 0, end = 0;  // [begin, end) into Effect::tokens
  bool empty() const { return begin >= end; }
};

// An expression as effect files write them in state values, initializers, annotations and
// compile arguments.
struct Expr {
  enum class Kind {
    Int,
    Float,
    Bool,
    String,  // literals; text holds the spelling (String: unquoted)
    Name,    // identifier: a parameter or an enum value
    Unary,
    Binary,
    Ternary,  // text holds the operator
    Call,     // text(args): a constructor such as float4(...) or an intrinsic
    Index,
    Member,        // children[0][children[1]], children[0].text
    InitList,      // { a, b, ... }
    Compile,       // compile <text=profile> <name>(children...)
    TextureRef,    // <t> (children[0]) as in Texture = <t>
    Null,          // NULL
    SamplerState,  // sampler_state { ... } (states in Expr::states)
    Asm,           // asm { ... }: D3D9 assembly, the tokens between the braces in `tokens`
  };
  Kind kind = Kind::Int;
  std::string text;
  std::string name;  // Compile: the function; Cast: the type
  std::vector<std::unique_ptr<Expr>> children;
  std::vector<struct StateAssignment> states;  // SamplerState only
  SourceLoc loc;
  SourceLoc name_loc;  // Compile: where the function name is
  TokenRange tokens;   // Asm: the assembly text's tokens (into Effect::tokens)

  Expr();
  ~Expr();
  Expr(Expr&&) noexcept;
  Expr& operator=(Expr&&) noexcept;
  std::unique_ptr<Expr> clone() const;
};

// A state assignment inside a pass or a sampler_state block: Name[index] = value;
struct StateAssignment {
  std::string name;
  std::unique_ptr<Expr> index;  // null when not indexed (ColorWriteEnable1 is its own state)
  std::unique_ptr<Expr> value;
  SourceLoc loc;        // the state name
  SourceLoc value_loc;  // the value
  StateAssignment();
  ~StateAssignment();
  StateAssignment(StateAssignment&&) noexcept;
  StateAssignment& operator=(StateAssignment&&) noexcept;
};

enum class BaseType {
  Void,
  Bool,
  Int,
  Uint,
  Half,
  Float,
  Double,
  String,
  Texture,
  Sampler,
  VertexShader,
  PixelShader,
  Struct,
  Other
};
enum class TextureDim { None, Any, Tex1D, Tex2D, Tex3D, Cube };

struct Type {
  BaseType base = BaseType::Other;
  uint32_t rows = 1, cols = 1;  // scalar 1x1, vector 1xN, matrix RxC
  bool is_matrix = false;
  TextureDim dim = TextureDim::None;  // textures and samplers
  std::string name;                   // as written: float4x4, texture2D, MyStruct, ...
  bool is_numeric() const {
    return base == BaseType::Bool || base == BaseType::Int || base == BaseType::Uint ||
           base == BaseType::Half || base == BaseType::Float || base == BaseType::Double;
  }
};

struct Annotation {
  Type type;
  std::string name;
  std::unique_ptr<Expr> value;
  SourceLoc loc;
};

struct Variable {
  std::string name;
  Type type;
  std::vector<uint32_t> array_dims;
  std::vector<std::string> storage;    // static, const, uniform, shared, extern, volatile
  std::vector<std::string> modifiers;  // row_major, column_major, precise, ...
  std::string semantic;
  std::string register_binding;  // register(...) contents, e.g. "c4" or "s0"
  std::vector<Annotation> annotations;
  std::unique_ptr<Expr> initializer;
  TokenRange init_tokens;  // the initializer as written
  std::string cbuffer;     // D3D10 cbuffer it sits in, if any
  TokenRange tokens;       // the whole declaration (static globals are re-emitted from it)
  TokenRange type_tokens;  // the type as written
  SourceLoc loc;

  bool has_storage(const char* s) const;
  bool is_static() const { return has_storage("static"); }
  // Effect parameters: the non-static globals the host can set.
  bool is_parameter() const { return !is_static(); }
};

struct StructMember {
  std::string name;
  Type type;
  std::vector<uint32_t> array_dims;
  std::string semantic;
  std::vector<std::string> modifiers;
  SourceLoc loc;
};

struct Struct {
  std::string name;
  bool anonymous = false;  // struct { ... } var; (name is generated)
  std::vector<StructMember> members;
  TokenRange tokens;  // "struct ... };" as written
  SourceLoc loc;
};

struct Param {
  std::vector<std::string> qualifiers;  // in, out, inout, uniform, centroid, linear, ...
  Type type;
  TokenRange type_tokens;
  std::string name;
  std::vector<uint32_t> array_dims;
  std::string semantic;
  std::string register_binding;  // register(...) contents of a uniform parameter, e.g. "s0"
  bool has_default = false;
  TokenRange default_tokens;
  SourceLoc loc;
  bool is_uniform() const;
  bool is_out() const;
  bool is_in() const;
};

struct Function {
  std::string name;
  Type return_type;
  TokenRange return_type_tokens;
  std::string return_semantic;
  std::vector<Param> params;
  TokenRange tokens;                    // the whole definition, attributes included
  bool is_definition = true;            // false for a prototype
  std::vector<std::string> referenced;  // identifiers used in the body (for reachability)
  SourceLoc loc;
  size_t uniform_param_count() const;
};

struct Pass {
  std::string name;  // may be empty
  std::vector<Annotation> annotations;
  std::vector<StateAssignment> states;
  SourceLoc loc;
};

struct Technique {
  std::string name;  // may be empty
  std::vector<Annotation> annotations;
  std::vector<Pass> passes;
  SourceLoc loc;
};

// Top-level items in source order, so the translator can re-emit HLSL in the user's order.
struct Item {
  enum class Kind { Struct, Function, Variable, Typedef, Pragma, Technique };
  Kind kind;
  uint32_t index;  // into the vector of that kind (Typedef/Pragma: into raw_items)
};

// A D3D10 state object: `BlendState b { SrcBlend = SRC_ALPHA; ... };`, set in a pass with
// SetBlendState(b, ...), SetDepthStencilState(d, ref) or SetRasterizerState(r).
struct StateObject {
  enum class Kind { Rasterizer, DepthStencil, Blend };
  Kind kind = Kind::Rasterizer;
  std::string name;
  std::vector<StateAssignment> states;
  SourceLoc loc;
};

struct Effect {
  std::vector<Token> tokens;  // the preprocessed token stream all ranges point into
  std::vector<StateObject> state_objects;
  std::vector<Struct> structs;
  std::vector<Function> functions;
  std::vector<Variable> variables;
  std::vector<Technique> techniques;
  std::vector<TokenRange> raw_items;  // typedefs and #pragma lines, re-emitted verbatim
  std::vector<Item> items;

  const Variable* find_variable(const std::string& name) const;
  const Struct* find_struct(const std::string& name) const;
  std::vector<const Function*> find_functions(const std::string& name) const;
  const Technique* find_technique(const std::string& name) const;
};

// Parses a preprocessed token stream. Syntax errors are collected; the parser recovers at the
// next ';' or '}' so one mistake does not hide the next.
// A stand-alone shader (fxc /T ps_3_0 /E main) is not an effect: fxc parses the effect syntax
// in it and ignores it (techniques of any version, fxgroups, state blocks after variables), and
// the effect-only rules (reserved words, annotation values) do not apply. The generated wrapper
// effect (`effect_file`) keeps its technique.
struct ParseOptions {
  bool standalone = false;
  uint32_t effect_file = 0;
};
std::unique_ptr<Effect> parse(std::vector<Token> tokens, Diagnostics& diags,
                              const ParseOptions& options = {});

// A readable dump of the AST, used by the golden tests and `fx9 translate --ast`.
std::string dump_ast(const Effect& effect);
// Re-spells an expression as HLSL (compile arguments, dumps).
std::string expr_to_hlsl(const Expr& e);
// Re-spells a token range with single spaces where the source had whitespace.
std::string spell_tokens(const Effect& effect, TokenRange range);
// The top-level arguments of the call whose '(' is at `open` (commas inside (), [] and {} do
// not split), one range each, ends at the ',' or ')'; `close` gets the ')', 0 when the list does
// not close before `end`. "()" has no arguments.
std::vector<TokenRange> call_arguments(const std::vector<Token>& tokens, uint32_t open,
                                       uint32_t end, uint32_t& close);
// The identifiers a token range uses, each once, in order (a function body's references).
std::vector<std::string> identifiers_in(const std::vector<Token>& tokens, TokenRange range);

// The sampler_state of a sampler, or of element `element` of a sampler array initialised with a
// list of them (sampler s[2] = { sampler_state { ... }, sampler_state { ... } }); null when none.
const Expr* sampler_state_of(const Variable& sampler, uint32_t element = 0);
// How many elements have a sampler_state of their own: the list's length, else 1.
uint32_t sampler_state_count(const Variable& sampler);
// The texture that sampler_state names (`Texture = <t>`, `(t)`, `t` or an element `<t[1]>`): a
// Name or Index expression, or null when it names none.
const Expr* sampler_texture(const Variable& sampler, uint32_t element = 0);

// The texture a pass binds to sampler stage `stage` with Texture[n] = <t>, or with
// Sampler[n] = (s) (s's texture): a Name or Index expression, or null when it binds none.
const Expr* pass_stage_texture(const Effect& effect, const Pass& pass, uint32_t stage);

// "1D", "2D", "3D" or "CUBE", as D3D9 spells sampler types and tex* intrinsics (Any: "2D").
const char* texture_dim_suffix(TextureDim dim);

// Parses a type name such as float4x4, half3, texture2D, samplerCUBE.
std::optional<Type> builtin_type(const std::string& name);

}  // namespace fx
