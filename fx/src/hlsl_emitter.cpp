#include "hlsl_emitter.h"

#include "d3d10_objects.h"
#include "fixed_function.h"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cstdlib>
#include <map>
#include <regex>

namespace fx {

namespace {

// Writes generated text line by line, remembering where each line and token came from.
class HlslWriter {
 public:
  HlslWriter() { map_.lines.emplace_back(); }

  // Generated text; `origin` is what errors in it should point at.
  void line(const std::string& text, SourceLoc origin = {}) {
    if (!at_line_start()) newline();
    map_.lines.back().origin = origin;
    if (origin.valid()) add_column(origin, "");
    out_ += text;
    newline();
  }

  // Re-emits user tokens, keeping their line structure so each maps to its own source line.
  void tokens(const Effect& fx, TokenRange range,
              const std::function<bool(uint32_t index, HlslWriter& w)>& rewrite = nullptr) {
    SourceLoc last;
    for (uint32_t i = range.begin; i < range.end; ++i) {
      const Token& t = fx.tokens[i];
      if (t.kind == TokenKind::End) break;
      // Generated code (asm_shader.h) keeps its own lines: tokens at one location that start
      // a line.
      bool new_line = !last.valid() || t.loc.file != last.file || t.loc.line != last.line ||
                      (t.line_start && t.loc == last);
      if (new_line && last.valid()) newline();
      if (at_line_start()) {
        map_.lines.back().origin = t.loc;
        out_ += std::string(t.loc.col > 1 ? std::min<uint32_t>(t.loc.col - 1, 80) : 0, ' ');
      } else if (t.space_before) {
        out_ += ' ';
      }
      last = t.loc;
      if (rewrite && rewrite(i, *this)) continue;
      token_text(t.text, t.loc);
    }
    if (!at_line_start()) newline();
  }

  // Text that stands in for a token at `loc`.
  void token_text(const std::string& text, SourceLoc loc) {
    add_column(loc, text);
    out_ += text;
  }

  void newline() {
    out_ += '\n';
    map_.lines.emplace_back();
    line_begin_ = out_.size();
  }
  bool at_line_start() const { return out_.size() == line_begin_; }

  StageSource finish() {
    StageSource s;
    s.text = std::move(out_);
    s.map = std::move(map_);
    return s;
  }

 private:
  void add_column(SourceLoc loc, const std::string& text) {
    auto& l = map_.lines.back();
    l.columns.push_back({uint32_t(out_.size() - line_begin_ + 1), loc});
    l.spellings.push_back(text);
    if (!l.origin.valid()) l.origin = loc;
  }
  std::string out_;
  size_t line_begin_ = 0;
  LineMap map_;
};

bool is_system_semantic(const std::string& s) {
  return s == "VPOS0" || s == "VFACE0" || s == "POSITION0" || s == "DEPTH0" || s == "PSIZE0";
}

std::string emitted_name(const std::string& function) {
  return function == "main" ? "fx9_main" : function;
}

std::string swizzle(uint32_t n) {
  return std::string("xyzw").substr(0, n);
}

std::string float_type(uint32_t n) {
  return n == 1 ? "float" : "float" + std::to_string(n);
}

class Emitter {
 public:
  Emitter(const Effect& fx, const StageRequest& req, const TranslateOptions& opt, Diagnostics& d)
      : fx_(fx), req_(req), opt_(opt), diags_(d) {}

  std::optional<StageSource> run() {
    size_t errors = diags_.error_count();
    const Function* fn = nullptr;
    find_split_arrays();
    if (req_.compile) {
      fn = compile_target(fx_, *req_.compile);
      if (!fn) {
        diags_.error(req_.compile->name_loc, "unknown function '" + req_.compile->name + "'");
        return std::nullopt;
      }
      reachability(*fn);
      find_object_calls();
      plan_rewrites();
    }
    // Every stage declares the static and const globals, generated ones too.
    for (const Variable& v : fx_.variables)
      if (v.is_static() || v.has_storage("const")) group_flat_initializers(v.tokens);
    preamble();
    body();
    if (fn)
      wrapper(*fn);
    else if (vertex() && req_.fixed_function_transform)
      fixed_function_stage(true);
    else if (vertex())
      generated_vertex_stage();
    else
      fixed_function_stage(false);
    if (diags_.error_count() != errors) return std::nullopt;
    StageSource s = w_.finish();
    s.samplers = samplers_;
    return s;
  }

 private:
  bool vertex() const { return req_.stage == Stage::Vertex; }

  void reachability(const Function& entry) {
    std::vector<std::string> work = {entry.name};
    for (const auto& arg : req_.compile->children) names_in(*arg, work);
    for (const Variable& v : fx_.variables)
      if (v.is_static())
        for (uint32_t i = v.init_tokens.begin; i < v.init_tokens.end; ++i)
          if (fx_.tokens[i].is_ident()) work.push_back(fx_.tokens[i].text);
    while (!work.empty()) {
      std::string name = work.back();
      work.pop_back();
      if (!reached_.insert(name).second) continue;
      for (const Function* f : fx_.find_functions(name))
        for (const std::string& r : f->referenced) work.push_back(r);
    }
  }

  // fxc converts arguments of user functions implicitly, truncating vectors (float4 to float,
  // with a warning); glslang finds no overload. With a single signature, each by-value numeric
  // argument is cast to its parameter's type.
  void convert_call_arguments(uint32_t name, uint32_t end) {
    std::vector<const Function*> fns = fx_.find_functions(fx_.tokens[name].text);
    if (fns.empty()) return;
    for (const Function* g : fns)
      if (g->params.size() != fns[0]->params.size()) return;
    const Function& fn = *fns[0];
    for (const Function* g : fns)
      for (size_t k = 0; k < fn.params.size(); ++k)
        if (spell_tokens(fx_, g->params[k].type_tokens) !=
            spell_tokens(fx_, fn.params[k].type_tokens))
          return;
    uint32_t close = 0;
    std::vector<TokenRange> args = call_arguments(fx_.tokens, name + 1, end, close);
    if (!close || args.empty() || args.size() != fn.params.size()) return;
    for (size_t k = 0; k < args.size(); ++k) {
      const Param& p = fn.params[k];
      if (p.is_out() || !p.array_dims.empty() || !p.type.is_numeric()) continue;
      inserts_[args[k].begin] += "(" + spell_tokens(fx_, p.type_tokens) + ")(";
      inserts_[args[k].end] = ")" + inserts_[args[k].end];
    }
  }

  // ( type [ N ] ) operand, where operand is a name with member and index suffixes or a
  // parenthesized group: the index one past the operand, or 0 when i does not start one.
  uint32_t array_cast_end(uint32_t i, uint32_t end) const {
    const auto& t = fx_.tokens;
    if (i + 6 >= end || !t[i].is("(") || !t[i + 1].is_ident() || !t[i + 2].is("[") ||
        t[i + 3].kind != TokenKind::IntLiteral || !t[i + 4].is("]") || !t[i + 5].is(")"))
      return 0;
    auto type = builtin_type(t[i + 1].text);
    if (!type || !type->is_numeric() || !parse_bounded_uint(t[i + 3].text, 65536, 0).value_or(0))
      return 0;
    uint32_t j = i + 6;
    auto skip_group = [&](const char* open, const char* close) {
      int depth = 0;
      for (; j < end; ++j) {
        if (t[j].is(open)) ++depth;
        if (t[j].is(close) && --depth == 0) return ++j, true;
      }
      return false;
    };
    if (t[j].is("(")) return skip_group("(", ")") ? j : 0;
    if (!t[j].is_ident()) return 0;
    ++j;
    while (j < end) {
      if (t[j].is(".") && j + 1 < end && t[j + 1].is_ident())
        j += 2;
      else if (t[j].is("[")) {
        if (!skip_group("[", "]")) return 0;
      } else
        break;
    }
    return j;
  }

  // D3D10 texture-object calls in reachable code: they need the helpers and size uniforms.
  void find_object_calls() {
    for (const Function& f : fx_.functions) {
      if (!reached_.count(f.name) || !f.is_definition) continue;
      for (uint32_t i = f.tokens.begin; i < f.tokens.end; ++i) {
        const Token& t = fx_.tokens[i];
        if (t.is_ident() && i + 1 < f.tokens.end && fx_.tokens[i + 1].is("(") &&
            kIntrinsicHelpers.count(t.text) && fx_.find_functions(t.text).empty())
          helpers_used_.insert(t.text);  // (a user's function of that name is no intrinsic)
        if (auto call = match_object_call(fx_, i, f.tokens.end)) {
          uses_objects_ = true;
          if (call->method == "Load" || call->method == "GetDimensions")
            size_uniforms_.insert(texture_size_uniform(call->texture));
        }
      }
    }
  }

  // Intrinsics glslang mistranslates or lacks, called through an fx9_ helper of the same
  // signature.
  static inline const std::map<std::string, const char*> kIntrinsicHelpers = {
      // D3D9's vertex-colour unpacking (fxc's definition): BGRA bytes to indices.
      {"D3DCOLORtoUBYTE4",
       "int4 fx9_D3DCOLORtoUBYTE4(float4 x) { return (int4)(x.zyxw * 255.001953); }"},
      // SPIR-V has no projective cube sampling; a direction's scale does not change the face.
      {"texCUBEproj",
       "float4 fx9_texCUBEproj(samplerCUBE s, float4 v) { return texCUBE(s, v.xyz / v.w); }"},
      // glslang's lit() multiplies n.h by m where HLSL raises it to the power m (every
      // Blinn-Phong material using lit() came out white).
      {"lit",
       "float4 fx9_lit(float n_dot_l, float n_dot_h, float m) {\n"
       "  return float4(1, max(n_dot_l, 0), (n_dot_l < 0 || n_dot_h < 0) ? 0 : pow(n_dot_h, m), 1);\n"
       "}"},
      // HLSL's noise() (texture shaders: tx_1_0 fill functions use it) has no GLSL counterpart:
      // gradient (Perlin) noise in [-1, 1], smooth, 0 at integer lattice points, as D3DX's is.
      {"noise",
       "float fx9_noise_hash(float3 p) {\n"
       "  p = frac(p * 0.3183099 + 0.1) * 17.0;\n"
       "  return frac(p.x * p.y * p.z * (p.x + p.y + p.z));\n"
       "}\n"
       "float fx9_noise_corner(float3 i, float3 f) {\n"
       "  float a = fx9_noise_hash(i) * 6.2831853, z = fx9_noise_hash(i + 17.17) * 2 - 1;\n"
       "  float r = sqrt(1 - z * z);\n"
       "  return dot(float3(r * cos(a), r * sin(a), z), f);\n"
       "}\n"
       "float fx9_noise(float3 p) {\n"
       "  float3 i = floor(p), f = frac(p);\n"
       "  float3 u = f * f * f * (f * (f * 6 - 15) + 10);\n"
       "  float x00 = lerp(fx9_noise_corner(i, f), fx9_noise_corner(i + float3(1, 0, 0), f - float3(1, 0, 0)), u.x);\n"
       "  float x10 = lerp(fx9_noise_corner(i + float3(0, 1, 0), f - float3(0, 1, 0)), fx9_noise_corner(i + float3(1, 1, 0), f - float3(1, 1, 0)), u.x);\n"
       "  float x01 = lerp(fx9_noise_corner(i + float3(0, 0, 1), f - float3(0, 0, 1)), fx9_noise_corner(i + float3(1, 0, 1), f - float3(1, 0, 1)), u.x);\n"
       "  float x11 = lerp(fx9_noise_corner(i + float3(0, 1, 1), f - float3(0, 1, 1)), fx9_noise_corner(i + float3(1, 1, 1), f - float3(1, 1, 1)), u.x);\n"
       "  return clamp(lerp(lerp(x00, x10, u.y), lerp(x01, x11, u.y), u.z), -1.0, 1.0);\n"
       "}\n"
       "float fx9_noise(float x) { return fx9_noise(float3(x, 0, 0)); }\n"
       "float fx9_noise(float2 x) { return fx9_noise(float3(x, 0)); }\n"
       "float fx9_noise(float4 x) { return fx9_noise(x.xyz + x.w * float3(0.71, 1.37, 2.13)); }"},
      // glslang passes HLSL's float exponent to GLSL's int-only ldexp.
      {"ldexp",
       "float fx9_ldexp(float x, float e) { return x * exp2(e); }\n"
       "float2 fx9_ldexp(float2 x, float2 e) { return x * exp2(e); }\n"
       "float3 fx9_ldexp(float3 x, float3 e) { return x * exp2(e); }\n"
       "float4 fx9_ldexp(float4 x, float4 e) { return x * exp2(e); }"},
  };

  // The declared type of a single-identifier argument (a parameter, a local declared before
  // `at`, a global) or of a cast to a built-in type: what the rewrites below need to know.
  std::optional<Type> token_type(const Function& f, TokenRange r, uint32_t at) const {
    const auto& t = fx_.tokens;
    if (r.end - r.begin >= 4 && t[r.begin].is("(") && t[r.begin + 1].is_ident() &&
        t[r.begin + 2].is(")"))
      if (auto b = builtin_type(t[r.begin + 1].text); b && b->is_numeric()) return b;
    if (r.end - r.begin == 1 && t[r.begin].kind == TokenKind::IntLiteral) {
      Type i;
      i.base = BaseType::Int;
      return i;
    }
    if (r.end - r.begin != 1 || !t[r.begin].is_ident()) return std::nullopt;
    const std::string& name = t[r.begin].text;
    std::optional<Type> local;
    for (uint32_t k = f.tokens.begin; k + 1 < at; ++k)
      if (t[k + 1].is_ident() && t[k + 1].text == name && t[k].is_ident())
        if (auto b = builtin_type(t[k].text); b && b->is_numeric()) local = b;
    if (local) return local;
    for (const Param& p : f.params)
      if (p.name == name) return p.array_dims.empty() ? std::optional<Type>(p.type) : std::nullopt;
    const Variable* v = fx_.find_variable(name);
    if (v && v->array_dims.empty() && v->type.is_numeric()) return v->type;
    return std::nullopt;
  }

  // Rewrites of reachable code that glslang needs and fxc does without, planned before the
  // preamble (which declares the helpers they call).
  void plan_rewrites() {
    const auto& t = fx_.tokens;
    for (const Function& f : fx_.functions) {
      if (!reached_.count(f.name) || !f.is_definition) continue;
      uint32_t body = f.tokens.begin;
      while (body < f.tokens.end && !t[body].is("{")) ++body;
      for (uint32_t i = body; i + 1 < f.tokens.end; ++i) {
        if (!t[i].is_ident() || !t[i + 1].is("(") || t[i - 1].is(".")) continue;
        uint32_t close = 0;
        std::vector<TokenRange> args = call_arguments(t, i + 1, f.tokens.end, close);
        if (t[i].text == "lerp" && args.size() == 3) {
          // glslang turns lerp of matrices into GLSL.std.450 FMix on matrix operands, which
          // SPIR-V forbids: lerp row by row instead.
          auto a = token_type(f, args[0], i);
          if (a && a->is_matrix) {
            renames_[i] = "fx9_lerp";
            matrix_lerps_.insert({a->rows, a->cols});
          }
        } else if (t[i].text == "mul" && args.size() == 2) {
          // mul(2, v), mul(i, v), mul(v, int4 m): fxc converts the integer side to float,
          // glslang finds the overloads ambiguous.
          auto a = token_type(f, args[0], i), b = token_type(f, args[1], i);
          auto is_int = [](const std::optional<Type>& x) {
            return x && (x->base == BaseType::Int || x->base == BaseType::Uint ||
                         x->base == BaseType::Bool);
          };
          if (is_int(a) == is_int(b)) continue;  // (an operand of unknown type is float)
          const auto& [ty, r] = is_int(a) ? std::pair{*a, args[0]} : std::pair{*b, args[1]};
          std::string f_type = ty.is_matrix ? "float" + std::to_string(ty.rows) + "x" +
                                                  std::to_string(ty.cols)
                                            : float_type(ty.cols);
          inserts_[r.begin] += "(" + f_type + ")(";
          inserts_[r.end] = ")" + inserts_[r.end];
        }
      }
      hoist_loop_variables(f, body);
      group_flat_initializers({body, f.tokens.end});
      // Reads of a split array go through its accessor: big[i] -> fx9_read_big(i).
      for (uint32_t i = body + 1; i + 1 < f.tokens.end; ++i) {
        if (!t[i].is_ident() || !split_arrays_.count(t[i].text) || !t[i + 1].is("[") ||
            t[i - 1].is("."))
          continue;
        int depth = 0;
        uint32_t close = i + 1;
        for (; close < f.tokens.end; ++close) {
          if (t[close].is("[")) ++depth;
          if (t[close].is("]") && --depth == 0) break;
        }
        if (close >= f.tokens.end) continue;
        renames_[i] = "fx9_read_" + t[i].text + "(";
        dropped_.insert(i + 1);
        object_closes_[close] = ")";
      }
    }
  }

  // float2 offsets[3] = { 0, 1, 1, 0, 1, 1 }: fxc fills vector (and matrix) array elements
  // from a flat list of scalars, glslang wants one initializer per element. Braces go around
  // each element's scalars (inserts_), where the count is exactly elements x components.
  void group_flat_initializers(TokenRange range) {
    const auto& t = fx_.tokens;
    for (uint32_t i = range.begin; i + 6 < range.end; ++i) {
      if (!t[i].is_ident() || !t[i + 1].is_ident() || !t[i + 2].is("[") || t[i].is("return"))
        continue;
      auto type = builtin_type(t[i].text);
      if (!type || !type->is_numeric()) continue;
      uint32_t per = type->rows * type->cols;
      if (per < 2) continue;
      uint32_t close = i + 3;
      while (close < range.end && !t[close].is("]")) ++close;
      if (close + 2 >= range.end || !t[close + 1].is("=") || !t[close + 2].is("{") ||
          t[close + 3].is("["))
        continue;
      std::optional<double> n;
      if (close == i + 4 && t[i + 3].kind == TokenKind::IntLiteral) {
        n = std::strtod(t[i + 3].text.c_str(), nullptr);
      } else if (close == i + 4 && t[i + 3].is_ident()) {
        Expr name;
        name.kind = Expr::Kind::Name;
        name.text = t[i + 3].text;
        n = eval_number(fx_, name, nullptr);
      } else if (const Variable* v = fx_.find_variable(t[i + 1].text);
                 v && v->loc == t[i + 1].loc && v->array_dims.size() == 1) {
        n = v->array_dims[0];
      }
      if (!n || *n < 1) continue;
      uint32_t list_close = 0;
      std::vector<TokenRange> elements = call_arguments(t, close + 2, range.end, list_close);
      while (!elements.empty() && elements.back().begin == elements.back().end) elements.pop_back();

      if (!list_close || elements.size() != size_t(*n) * per) continue;
      bool flat = std::none_of(elements.begin(), elements.end(),
                               [&](const TokenRange& e) { return t[e.begin].is("{"); });
      if (!flat) continue;
      for (size_t e = 0; e < elements.size(); e += per) {
        inserts_[elements[e].begin] += "{";
        uint32_t after = elements[e + per - 1].end;
        inserts_[after] = "}" + inserts_[after];
      }
      i = list_close;
    }
  }

  // Tokens spelled as spell_tokens does, with the planned inserts.
  std::string spell_with_inserts(TokenRange range) {
    std::string s;
    for (uint32_t i = range.begin; i < range.end && i < fx_.tokens.size(); ++i) {
      const Token& t = fx_.tokens[i];
      if (i > range.begin && t.space_before) s += ' ';
      if (auto insert = inserts_.find(i); insert != inserts_.end()) s += insert->second;
      s += t.text;
    }
    return s;
  }

  // fxc's older scoping: a variable declared in a for statement stays visible after the loop
  // (for (int i = 0; ...) {} ... for (i = 0; ...)). Where the enclosing block uses it after
  // the loop, the declaration moves in front of the loop: `int i = 0; for (; ...)`.
  void hoist_loop_variables(const Function& f, uint32_t body) {
    const auto& t = fx_.tokens;
    uint32_t end = f.tokens.end;
    auto match = [&](uint32_t open, const char* o, const char* c) -> uint32_t {
      int depth = 0;
      for (uint32_t j = open; j < end; ++j) {
        if (t[j].is(o)) ++depth;
        if (t[j].is(c) && --depth == 0) return j;
      }
      return 0;
    };
    for (uint32_t i = body + 1; i + 4 < end; ++i) {
      if (!t[i].is("for") || !t[i + 1].is("(") || !t[i + 2].is_ident() || !t[i + 3].is_ident())
        continue;
      auto type = builtin_type(t[i + 2].text);
      if (!type || !type->is_numeric()) continue;
      // Only a loop that is a statement of a block (not the body of an unbraced if).
      const Token& before = t[i - 1];
      if (!before.is(";") && !before.is("{") && !before.is("}")) continue;
      const std::string& name = t[i + 3].text;
      uint32_t header_close = match(i + 1, "(", ")");
      if (!header_close) continue;
      uint32_t semi = i + 2;
      for (int depth = 0; semi < header_close; ++semi) {
        if (t[semi].is("(")) ++depth;
        if (t[semi].is(")")) --depth;
        if (t[semi].is(";") && depth == 0) break;
      }
      if (semi >= header_close) continue;
      uint32_t loop_end = header_close + 1;
      if (loop_end < end && t[loop_end].is("{")) {
        loop_end = match(loop_end, "{", "}");
      } else {
        for (int depth = 0; loop_end < end; ++loop_end) {
          if (t[loop_end].is("(") || t[loop_end].is("{")) ++depth;
          if (t[loop_end].is(")") || t[loop_end].is("}")) --depth;
          if (t[loop_end].is(";") && depth == 0) break;
        }
      }
      if (!loop_end || loop_end >= end) continue;
      bool used = false;
      int depth = 0;
      for (uint32_t j = loop_end + 1; j < end && !used; ++j) {
        if (t[j].is("{")) ++depth;
        if (t[j].is("}") && --depth < 0) break;
        if (!t[j].is_ident() || t[j].text != name || t[j - 1].is(".")) continue;
        // Declared again (for (int i ...), int i;): that one is visible from there on.
        if (t[j - 1].is_ident() && builtin_type(t[j - 1].text)) break;
        used = true;
      }
      if (!used) continue;
      diags_.warning(t[i + 3].loc, "'" + name +
                                       "' is used after the for loop that declares it; fxc's "
                                       "older scoping keeps it visible there");
      renames_[i] = spell_tokens(fx_, {i + 2, semi}) + "; for";
      for (uint32_t k = i + 2; k < semi; ++k) dropped_.insert(k);
    }
  }

  // glslang writes a constant array of more than 65532 elements as one OpConstantComposite
  // whose 16-bit word count wraps (invalid SPIR-V): such arrays are declared in chunks, one
  // array each, read through an accessor.
  static constexpr uint32_t kSplitChunk = 16384;
  void find_split_arrays() {
    for (const Variable& v : fx_.variables)
      if ((v.is_static() || v.has_storage("const")) && v.array_dims.size() == 1 &&
          v.array_dims[0] > 65532 && v.type.is_numeric() && v.initializer &&
          v.initializer->kind == Expr::Kind::InitList &&
          v.initializer->children.size() == v.array_dims[0])
        split_arrays_.insert(v.name);
  }
  void split_array(const Variable& v) {
    uint32_t close = 0;
    std::vector<TokenRange> elements =
        call_arguments(fx_.tokens, v.init_tokens.begin, v.init_tokens.end, close);
    std::string type = spell_tokens(fx_, v.type_tokens);
    uint32_t chunks = (v.array_dims[0] + kSplitChunk - 1) / kSplitChunk;
    // One array per chunk (arrays of arrays need GLSL 4.30 / ESSL 3.10).
    std::string read = "";
    for (uint32_t c = 0; c < chunks; ++c) {
      std::string name = "fx9_split_" + v.name + std::to_string(c);
      std::string text = "static const " + type + " " + name + "[" + std::to_string(kSplitChunk) +
                         "] = {";
      for (uint32_t k = 0; k < kSplitChunk; ++k) {
        size_t e = size_t(c) * kSplitChunk + k;
        text += (k ? ", " : " ") +
                (e < elements.size() ? spell_tokens(fx_, elements[e]) : "(" + type + ")0");
      }
      w_.line(text + " };", v.loc);
      std::string element = name + "[i - " + std::to_string(c * kSplitChunk) + "]";
      read += c + 1 < chunks ? "i < " + std::to_string((c + 1) * kSplitChunk) + " ? " + element + " : "
                             : element;
    }
    w_.line(type + " fx9_read_" + v.name + "(int i) { return " + read + "; }", v.loc);
  }

  // Helpers for the matrix lerps plan_rewrites found.
  std::string matrix_lerp_helpers() const {
    std::string out;
    for (const auto& [rows, cols] : matrix_lerps_) {
      std::string m = "float" + std::to_string(rows) + "x" + std::to_string(cols);
      for (bool per_element : {false, true}) {
        out += m + " fx9_lerp(" + m + " a, " + m + " b, " + (per_element ? m : "float") +
               " s) { return " + m + "(";
        for (uint32_t r = 0; r < rows; ++r)
          out += (r ? ", " : "") + std::string("lerp(a[") + std::to_string(r) + "], b[" +
                 std::to_string(r) + "], s" + (per_element ? "[" + std::to_string(r) + "]" : "") +
                 ")";
        out += "); }\n";
      }
    }
    return out;
  }

  void lines(const std::string& text) {
    for (size_t b = 0, e; b < text.size(); b = e + 1) {
      e = text.find('\n', b);
      if (e == std::string::npos) e = text.size();
      w_.line(text.substr(b, e - b));
    }
  }

  static void names_in(const Expr& e, std::vector<std::string>& out) {
    if (e.kind == Expr::Kind::Name || e.kind == Expr::Kind::Call) out.push_back(e.text);
    for (const auto& c : e.children) names_in(*c, out);
  }

  void preamble() {
    w_.line("// Generated by fx9 from an effect file; do not edit.");
    w_.line("#define fixed half");
    w_.line("#define fixed2 half2");
    w_.line("#define fixed3 half3");
    w_.line("#define fixed4 half4");
    // The Windows-header spellings fxc takes as types (DWORD c = 0xff202080;); glslang knows
    // only HLSL's own dword, float, int and bool.
    w_.line("#define DWORD dword");
    w_.line("#define FLOAT float");
    w_.line("#define INT int");
    w_.line("#define BOOL bool");
    // glslang writes integer and bool matrices (int4x4 pattern = {...}) as SPIR-V matrices of
    // integers, which SPIR-V forbids; D3D9's shader models compute them as floats anyway.
    // (int|uint|dword|bool)[1-4]x[1-4], tested by hand: this scans every token of the effect.
    auto integer_matrix = [](const std::string& t) {
      size_t n = t.size();
      if (n < 6 || n > 8 || t[n - 2] != 'x' || t[n - 1] < '1' || t[n - 1] > '4' || t[n - 3] < '1' || t[n - 3] > '4')
        return false;
      std::string_view base(t.data(), n - 3);
      return base == "int" || base == "uint" || base == "dword" || base == "bool";
    };
    std::set<std::string> matrix_types;
    for (const Token& t : fx_.tokens)
      if (t.is_ident() && integer_matrix(t.text)) matrix_types.insert(t.text);
    for (const std::string& m : matrix_types)
      w_.line("#define " + m + " float" + m.substr(m.size() - 3));
    // D3D9's shader models have no double precision: fxc compiles double as float there.
    w_.line("#define double float");
    for (int n = 1; n <= 4; ++n) {
      w_.line("#define double" + std::to_string(n) + " float" + std::to_string(n));
      for (int m = 1; m <= 4; ++m)
        w_.line("#define double" + std::to_string(n) + "x" + std::to_string(m) + " float" +
                std::to_string(n) + "x" + std::to_string(m));
    }
    if (vertex()) {
      w_.line("float4 fx9_RenderTargetSize;  // (W, H, 1/W, 1/H) of the render target");
    } else {
      w_.line("float4 fx9_AlphaTest;  // (D3DCMPFUNC or 0 = off, reference in 0..1, 0, 0)");
      // D3DCMPFUNC minus one is a mask of the outcomes it accepts: 1 less, 2 equal, 4 greater.
      // The bit is tested in float arithmetic (exact for these small integers) so that targets
      // without integer bitwise operations (GLSL ES 1.00) can express it.
      w_.line("bool fx9_alpha_pass(float a) {");
      w_.line("  float f = fx9_AlphaTest.x; float r = fx9_AlphaTest.y;");
      w_.line("  float outcome = a < r ? 1.0 : (a == r ? 2.0 : 4.0);");
      w_.line("  return f == 0.0 || fmod(floor((f - 1.0) / outcome), 2.0) >= 1.0;");
      w_.line("}");
    }
    w_.line("float4 fx9_widen(float v) { return float4(v, 0, 0, 1); }");
    w_.line("float4 fx9_widen(float2 v) { return float4(v, 0, 1); }");
    w_.line("float4 fx9_widen(float3 v) { return float4(v, 1); }");
    w_.line("float4 fx9_widen(float4 v) { return v; }");
    for (const std::string& u : size_uniforms_)
      w_.line("float4 " + u + ";  // (width, height, depth, mip levels) of the bound texture");
    for (const std::string& h : helpers_used_) lines(kIntrinsicHelpers.at(h));
    if (!matrix_lerps_.empty()) lines(matrix_lerp_helpers());
    if (uses_objects_) lines(object_call_helpers());
  }

  std::string sampler_type(const Variable& v) {
    TextureDim dim = v.type.dim;
    if (const Expr* e = dim == TextureDim::Any ? sampler_texture(v) : nullptr) {
      if (e->kind == Expr::Kind::Index) e = e->children[0].get();
      if (const Variable* t = e->kind == Expr::Kind::Name ? fx_.find_variable(e->text) : nullptr)
        dim = t->type.dim;
    }
    if (dim == TextureDim::Any) {
      // An untyped sampler with an untyped texture: follow how the code samples it.
      for (const Function& f : fx_.functions) {
        if (!reached_.count(f.name)) continue;
        for (uint32_t i = f.tokens.begin; i + 2 < f.tokens.end; ++i) {
          const Token& t = fx_.tokens[i];
          if (!t.is_ident() || !fx_.tokens[i + 1].is("(") || fx_.tokens[i + 2].text != v.name)
            continue;
          if (t.text.rfind("tex3D", 0) == 0)
            dim = TextureDim::Tex3D;
          else if (t.text.rfind("texCUBE", 0) == 0)
            dim = TextureDim::Cube;
          else if (t.text.rfind("tex1D", 0) == 0 && dim == TextureDim::Any)
            dim = TextureDim::Tex1D;
        }
      }
    }
    return std::string("sampler") + texture_dim_suffix(dim);
  }

  static std::string dims(const std::vector<uint32_t>& d) {
    std::string s;
    for (uint32_t n : d) s += "[" + std::to_string(n) + "]";
    return s;
  }

  // Parameters written by reachable code become static copies of a renamed uniform, since
  // glslang refuses writes to uniforms and fxc allows them.
  bool written(const std::string& name) const {
    static const std::set<std::string> kAssign = {
        "=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^=", "++", "--"};
    for (const Function& f : fx_.functions) {
      if (!reached_.count(f.name) || !f.is_definition) continue;
      for (uint32_t i = f.tokens.begin; i < f.tokens.end; ++i) {
        const Token& t = fx_.tokens[i];
        if (!t.is_ident() || t.text != name) continue;
        if (i > f.tokens.begin && fx_.tokens[i - 1].is(".")) continue;
        if (i > f.tokens.begin && (fx_.tokens[i - 1].is("++") || fx_.tokens[i - 1].is("--")))
          return true;
        uint32_t j = i + 1;
        while (j < f.tokens.end) {
          if (fx_.tokens[j].is(".") && j + 1 < f.tokens.end)
            j += 2;
          else if (fx_.tokens[j].is("[")) {
            int depth = 0;
            while (j < f.tokens.end) {
              if (fx_.tokens[j].is("[")) ++depth;
              if (fx_.tokens[j].is("]") && --depth == 0) break;
              ++j;
            }
            ++j;
          } else
            break;
        }
        if (j < f.tokens.end && fx_.tokens[j].kind == TokenKind::Punct &&
            kAssign.count(fx_.tokens[j].text))
          return true;
      }
    }
    return false;
  }

  void body() {
    std::set<uint32_t> emitted_statements;
    for (const Item& item : fx_.items) {
      switch (item.kind) {
        case Item::Kind::Pragma:
        case Item::Kind::Typedef:
          w_.tokens(fx_, fx_.raw_items[item.index]);
          break;
        case Item::Kind::Struct: {
          const Struct& st = fx_.structs[item.index];
          w_.tokens(fx_, st.tokens, [&](uint32_t i, HlslWriter& w) {
            if (!st.anonymous || i != st.tokens.begin) return false;
            w.token_text("struct " + st.name, fx_.tokens[i].loc);
            return true;
          });
          break;
        }
        case Item::Kind::Technique:
          break;
        case Item::Kind::Function: {
          const Function& f = fx_.functions[item.index];
          if (!req_.compile || !reached_.count(f.name)) break;
          function_body(f);
          break;
        }
        case Item::Kind::Variable: {
          const Variable& v = fx_.variables[item.index];
          BaseType b = v.type.base;
          if (b == BaseType::Texture || b == BaseType::String || b == BaseType::VertexShader ||
              b == BaseType::PixelShader)
            break;
          if (b == BaseType::Sampler) {
            if (v.is_static()) break;
            samplers_.insert(v.name);
            w_.line(sampler_type(v) + " " + v.name + dims(v.array_dims) + ";", v.loc);
            break;
          }
          if ((v.is_static() || v.has_storage("const")) && split_arrays_.count(v.name)) {
            split_array(v);
            break;
          }
          if (v.is_static()) {
            if (emitted_statements.insert(v.tokens.begin).second) {
              int skip = 0;
              w_.tokens(fx_, v.tokens, [&](uint32_t i, HlslWriter& w) {
                if (skip > 0) return --skip, true;
                auto insert = inserts_.find(i);
                std::string before = insert == inserts_.end() ? "" : insert->second;
                if (std::vector<std::string> parts = matrix_swizzle_parts(i, v.tokens);
                    !parts.empty()) {
                  w.token_text(before + matrix_swizzle_read(fx_.tokens[i].text, parts),
                               fx_.tokens[i].loc);
                  skip = 2;
                  return true;
                }
                if (insert == inserts_.end()) return false;
                w.token_text(before + fx_.tokens[i].text, fx_.tokens[i].loc);
                return true;
              });
            }
            break;
          }
          std::string mods;
          for (const std::string& m : v.modifiers)
            if (m == "row_major" || m == "column_major") mods += m + " ";
          // struct S { ... } v; has no type tokens of its own.
          std::string type =
              v.type_tokens.empty() ? v.type.name : spell_tokens(fx_, v.type_tokens);
          if (v.has_storage("const") && !v.init_tokens.empty()) {
            // Non-static const globals are compile-time values in fxc; glslang folds them.
            w_.line("static const " + mods + type + " " + v.name + dims(v.array_dims) + " = " +
                        spell_with_inserts(v.init_tokens) + ";",
                    v.loc);
          } else if (req_.compile && written(v.name)) {
            w_.line(mods + type + " fx9_uniform_" + v.name + dims(v.array_dims) + ";", v.loc);
            w_.line("static " + mods + type + " " + v.name + dims(v.array_dims) +
                        " = fx9_uniform_" + v.name + ";",
                    v.loc);
          } else {
            w_.line(mods + type + " " + v.name + dims(v.array_dims) + ";", v.loc);
          }
          break;
        }
      }
    }
  }

  // M._m00_m11 (several matrix components) -> floatN(M._m00, M._m11): glslang writes invalid
  // SPIR-V for multi-component matrix swizzles (in functions and in static initializers alike).
  // The components when token i starts one within `range`, else none.
  std::vector<std::string> matrix_swizzle_parts(uint32_t i, TokenRange range) const {
    static const std::regex kMatrixSwizzle("^((_m[0-3][0-3]){2,4}|(_[1-4][1-4]){2,4})$");
    const Token& t = fx_.tokens[i];
    if (!t.is_ident() || i + 2 >= range.end || !fx_.tokens[i + 1].is(".") ||
        !fx_.tokens[i + 2].is_ident() ||
        !std::regex_match(fx_.tokens[i + 2].text, kMatrixSwizzle) ||
        (i > range.begin && fx_.tokens[i - 1].is(".")))
      return {};
    const std::string& sw = fx_.tokens[i + 2].text;
    size_t part = sw[1] == 'm' ? 4 : 3;
    std::vector<std::string> parts;
    for (size_t k = 0; k < sw.size(); k += part) parts.push_back(sw.substr(k, part));
    return parts;
  }
  static std::string matrix_swizzle_read(const std::string& matrix,
                                         const std::vector<std::string>& parts) {
    std::string text = float_type(uint32_t(parts.size())) + "(";
    for (size_t k = 0; k < parts.size(); ++k) text += (k ? ", " : "") + matrix + "." + parts[k];
    return text + ")";
  }

  void function_body(const Function& f) {
    uint32_t body = f.tokens.begin;  // the '{' that opens the body
    while (body < f.tokens.end && !fx_.tokens[body].is("{")) ++body;
    w_.tokens(fx_, f.tokens, [&](uint32_t i, HlslWriter& w) {
      const Token& t = fx_.tokens[i];
      if (auto insert = inserts_.find(i); insert != inserts_.end()) {
        w.token_text(insert->second, t.loc);
        inserts_.erase(insert);
      }
      if (dropped_.count(i)) return true;
      if (auto rename = renames_.find(i); rename != renames_.end()) {
        w.token_text(rename->second, t.loc);
        return true;
      }
      if (i > body && t.is_ident() && i + 1 < f.tokens.end && fx_.tokens[i + 1].is("(") &&
          !fx_.tokens[i - 1].is("."))
        convert_call_arguments(i, f.tokens.end);
      if (std::vector<std::string> parts = matrix_swizzle_parts(i, f.tokens); !parts.empty()) {
        // An assignment statement (m._m00_m10_m20_m30 = v;) stores element by element through
        // a temporary: { float4 fx9_sw0 = v; m._m00 = fx9_sw0.x; ... }.
        static const std::set<std::string> kAssignOps = {"=", "+=", "-=", "*=", "/="};
        const Token& prev = fx_.tokens[i - 1];
        uint32_t semi = i + 3;
        for (int depth = 0; semi < f.tokens.end; ++semi) {
          const Token& x = fx_.tokens[semi];
          if (x.is("(") || x.is("[") || x.is("{")) ++depth;
          if (x.is(")") || x.is("]") || x.is("}")) --depth;
          if (depth < 0 || (x.is(";") && depth == 0)) break;
        }
        if (i + 3 < f.tokens.end && fx_.tokens[i + 3].kind == TokenKind::Punct &&
            kAssignOps.count(fx_.tokens[i + 3].text) &&
            (prev.is(";") || prev.is("{") || prev.is("}") || prev.is("else")) &&
            semi < f.tokens.end && fx_.tokens[semi].is(";")) {
          std::string temp = "fx9_sw" + std::to_string(swizzle_temps_++);
          const std::string& op = fx_.tokens[i + 3].text;
          w.token_text("{ " + float_type(uint32_t(parts.size())) + " " + temp + " = ", t.loc);
          std::string stores = ";";
          for (size_t k = 0; k < parts.size(); ++k)
            stores += " " + t.text + "." + parts[k] + " " + op + " " + temp + "." + "xyzw"[k] + ";";
          object_closes_[semi] = stores + " }";
          skip_ = 3;
          return true;
        }
        w.token_text(matrix_swizzle_read(t.text, parts), t.loc);
        skip_ = 2;
        return true;
      }
      // A user function named main would collide with the SPIR-V entry point (glslang then
      // writes invalid SPIR-V): it is emitted as fx9_main.
      if (helpers_used_.count(t.text) && i + 1 < f.tokens.end && fx_.tokens[i + 1].is("(")) {
        w.token_text("fx9_" + t.text, t.loc);
        return true;
      }
      if (t.is_ident() && t.text == "main" && !(i > f.tokens.begin && fx_.tokens[i - 1].is("."))) {
        w.token_text(emitted_name("main"), t.loc);
        return true;
      }
      // Geometry-shader primitive words are plain names in D3D9 HLSL (float3 point = ...) but
      // keywords to glslang: renamed where they name something (a primitive qualifier is
      // followed by its type, a name); locals and parameters only (members and globals keep
      // their names, which the interface and the reflection use).
      static const std::set<std::string> kPrimitiveWords = {"point", "line", "triangle", "lineadj",
                                                            "triangleadj"};
      if (t.is_ident() && kPrimitiveWords.count(t.text) && i + 1 < f.tokens.end &&
          !fx_.tokens[i + 1].is_ident() && !(i > f.tokens.begin && fx_.tokens[i - 1].is(".")) &&
          !fx_.find_variable(t.text)) {
        w.token_text("fx9_" + t.text, t.loc);
        return true;
      }
      if (uint32_t end = array_cast_end(i, f.tokens.end)) {
        // (float[4])v -> { (v)[0], (v)[1], (v)[2], (v)[3] }: glslang has no array casts.
        uint32_t n = parse_bounded_uint(fx_.tokens[i + 3].text, 65536, 0).value_or(0);
        std::string operand = spell_tokens(fx_, {i + 6, end});
        std::string text = "{";
        for (uint32_t k = 0; k < n; ++k) {
          std::string index = n > 4 ? "[" + std::to_string(k / 4) + "][" + std::to_string(k % 4) + "]"
                                    : "[" + std::to_string(k) + "]";
          text += (k ? ", (" : " (") + operand + ")" + index;
        }
        w.token_text(text + " }", t.loc);
        skip_ = int(end - i) - 1;
        return true;
      }
      if (auto close = object_closes_.find(i); close != object_closes_.end()) {
        w.token_text(close->second, t.loc);
        return true;
      }
      if (skip_ > 0) {
        --skip_;
        return true;
      }
      // tex.Sample(s, uv) and the other D3D10 object calls: see d3d10_objects.h.
      if (auto call = match_object_call(fx_, i, f.tokens.end)) {
        ObjectCallRewrite r = rewrite_object_call(fx_, *call);
        w.token_text(r.prefix, t.loc);
        object_closes_[call->close] = r.close;
        skip_ = int(call->first_kept - i) - 1;
        return true;
      }
      return false;
    });
  }

  // ---- the wrapper entry point ----

  // A compile argument or parameter default, converted to the parameter's type: glslang folds
  // `{1, 2, 3, 4}` or a bare `0` passed for a float4 into wrong code.
  std::string arg_for(const Param& p, size_t& next_arg) {
    const auto& args = req_.compile->children;
    std::string text;
    bool list = false;
    if (next_arg < args.size()) {
      const Expr& e = *args[next_arg++];
      list = e.kind == Expr::Kind::InitList;
      if (list)
        for (size_t k = 0; k < e.children.size(); ++k)
          text += (k ? ", " : "") + expr_to_hlsl(*e.children[k]);
      else
        text = expr_to_hlsl(e);
    } else if (p.has_default) {
      TokenRange r = p.default_tokens;
      list = r.end - r.begin >= 2 && fx_.tokens[r.begin].is("{") && fx_.tokens[r.end - 1].is("}");
      text = spell_tokens(fx_, list ? TokenRange{r.begin + 1, r.end - 1} : r);
    } else {
      return "0";  // validate_effect has already reported the missing argument
    }
    if (!p.array_dims.empty() || !p.type.is_numeric()) return text;
    std::string type = spell_tokens(fx_, p.type_tokens);
    return list ? type + "(" + text + ")" : "(" + type + ")(" + text + ")";
  }

  // Statements that store a vector value into an interface leaf, and the leaf's value.
  static std::string assign(const InterfaceLeaf& leaf, const std::string& value) {
    if (leaf.elements.empty()) return leaf.path + " = " + value + ";";
    std::string s;
    for (size_t c = 0; c < leaf.elements.size(); ++c)
      s += (c ? " " : "") + leaf.elements[c] + " = (" + value + ")." + "xyzw"[c] + ";";
    return s;
  }
  static std::string read(const InterfaceLeaf& leaf) {
    if (leaf.elements.empty()) return leaf.path;
    std::string s = float_type(uint32_t(leaf.elements.size())) + "(";
    for (size_t c = 0; c < leaf.elements.size(); ++c) s += (c ? ", " : "") + leaf.elements[c];
    return s + ")";
  }

  void wrapper(const Function& fn) {
    std::vector<InterfaceLeaf> ins, outs;
    if (!entry_interface(fx_, fn, false, ins, diags_) ||
        !entry_interface(fx_, fn, true, outs, diags_))
      return;
    SourceLoc at = req_.compile->loc;
    std::vector<std::string> params, pre, post;
    bool fragcoord = false, front = false;
    // Locals standing in for each parameter and the return value.
    std::vector<std::string> call_args;
    size_t next_arg = 0;
    for (size_t i = 0; i < fn.params.size(); ++i) {
      const Param& p = fn.params[i];
      if (p.is_uniform()) {
        call_args.push_back(arg_for(p, next_arg));
        continue;
      }
      std::string local = "fx9_p" + std::to_string(i);
      pre.push_back(spell_tokens(fx_, p.type_tokens) + " " + local + dims(p.array_dims) + ";");
      call_args.push_back(local);
    }
    // Inputs.
    for (size_t k = 0; k < ins.size(); ++k) {
      const InterfaceLeaf& leaf = ins[k];
      std::string in = "fx9_in" + std::to_string(k);
      uint32_t n = leaf.type.cols;
      std::string cast = "(" + leaf.type.name + ")";
      if (vertex() && leaf.semantic == "_INDEX0") {
        // MikuMikuEffect's vertex number: no attribute, the draw's own vertex index.
        params.push_back("in uint " + in + " : SV_VertexID");
        pre.push_back(assign(leaf, cast + in));
      } else if (vertex()) {
        params.push_back("in " + leaf.type.name + " " + in + " : " + leaf.semantic);
        pre.push_back(assign(leaf, in));
      } else if (leaf.semantic == "VPOS0" || leaf.semantic == "POSITION0") {
        fragcoord = true;
        // D3D9's VPOS is the integer pixel; GL's fragment centre is at +0.5.
        // VPOS as float4 reads (x, y, 0, 1); POSITION in a pixel shader reads the fragment
        // position as GL has it.
        std::string v = leaf.semantic == "VPOS0"
                            ? "float4(fx9_fragcoord.xy - 0.5, 0.0, 1.0)." + swizzle(n)
                            : "fx9_fragcoord." + swizzle(n);
        pre.push_back(assign(leaf, cast + "(" + v + ")"));
      } else if (leaf.semantic == "VFACE0") {
        front = true;
        pre.push_back(assign(leaf, cast + "(fx9_front ? 1.0 : -1.0)"));
      } else if (req_.available_varyings && !req_.available_varyings->count(leaf.semantic)) {
        diags_.warning(leaf.loc, "the pixel shader reads " + leaf.semantic +
                                     ", which the vertex shader does not write; it reads 0");
        pre.push_back(assign(leaf, cast + "0"));
      } else {
        std::string interp;
        for (const std::string& m : leaf.modifiers)
          if (m == "nointerpolation" || m == "centroid" || m == "linear" || m == "noperspective" ||
              m == "sample")
            interp += m + " ";
        // D3D9 interpolates pixel-shader COLOR inputs with centroid sampling, or not at all
        // under ShadeMode = FLAT.
        bool color = leaf.semantic.rfind("COLOR", 0) == 0;
        if (color && req_.flat_colors) interp = "nointerpolation ";
        else if (color && interp.find("centroid") == std::string::npos) interp += "centroid ";
        params.push_back(interp + "in float4 " + in + " : " + leaf.semantic);
        // The vertex stage sits 1/128 pixel short of D3D9's half-pixel shift vertically (the
        // fill rule, see below): its screen-space slope moves each varying back to the value
        // D3D9 interpolates at the pixel centre (exact for affine varyings).
        bool flat = interp.find("nointerpolation") != std::string::npos;
        std::string value = opt_.d3d9_pixel_offset && !flat
                                ? "(" + in + " - ddy(" + in + ") * (1.0 / 128.0))"
                                : in;
        pre.push_back(assign(leaf, cast + value + "." + swizzle(n)));
      }
    }
    if (fragcoord) params.push_back("in float4 fx9_fragcoord : SV_Position");
    if (front) params.push_back("in bool fx9_front : SV_IsFrontFace");
    // Outputs.
    bool has_position = false, has_color0 = false;
    for (size_t k = 0; k < outs.size(); ++k) {
      const InterfaceLeaf& leaf = outs[k];
      std::string out = "fx9_out" + std::to_string(k);
      uint32_t n = leaf.type.cols;
      std::string value = "fx9_widen((" + float_type(n) + ")" + read(leaf) + ")";
      if (vertex()) {
        if (leaf.semantic == "POSITION0") {
          has_position = true;
          params.push_back("out float4 fx9_position : SV_Position");
          post.push_back("fx9_position = " + value + ";");
        } else if (leaf.semantic == "PSIZE0") {
          params.push_back("out float fx9_psize : PSIZE");
          post.push_back("fx9_psize = (float)" + leaf.path + ";");
        } else {
          bool sat = opt_.saturate_vs_colors && req_.profile.saturates_colors() &&
                     leaf.semantic.rfind("COLOR", 0) == 0;
          params.push_back("out float4 " + out + " : " + leaf.semantic);
          post.push_back(out + " = " + (sat ? "saturate(" + value + ")" : value) + ";");
        }
      } else {
        if (leaf.semantic == "DEPTH0") {
          params.push_back("out float fx9_depth : SV_Depth");
          post.push_back("fx9_depth = (float)" + leaf.path + ";");
        } else if (leaf.semantic.rfind("COLOR", 0) == 0) {
          std::string index = leaf.semantic.substr(5);
          if (index == "0") has_color0 = true;
          params.push_back("out float4 fx9_color" + index + " : SV_Target" + index);
          post.push_back("fx9_color" + index + " = " + value + ";");
        } else {
          diags_.error(leaf.loc, "pixel shader output semantic '" + leaf.semantic +
                                     "' is not COLORn or DEPTH");
        }
      }
    }
    if (vertex() && !has_position) {
      // The mistake is the use (often a pixel-shader function compiled as a vertex shader).
      diags_.error(req_.compile->name_loc, "'" + fn.name + "' writes no POSITION, so it cannot be compiled as a vertex shader");
      diags_.note(fn.loc, "'" + fn.name + "' declared here");
    }
    if (vertex() && has_position && opt_.d3d9_pixel_offset)
      // Half a pixel right and down: GL's pixel centres land where D3D9's are. Vertically it is
      // 1/128 pixel short of half (as wined3d: more than llvmpipe's 1/256 subpixel step), so a
      // horizontal edge through pixel centres covers the row
      // below it as D3D9's top-left rule does (GL with an upper-left origin would drop it).
      post.push_back(
          "fx9_position.xy += float2(fx9_RenderTargetSize.z, -fx9_RenderTargetSize.w * (63.0 / "
          "64.0)) * fx9_position.w;");
    if (!vertex() && has_color0 && req_.fog_after_shader && req_.pass) {
      // D3D9 fogs a 1.x-2.x pixel shader's colour as it fogs the texture stages' (Wine's
      // fog_with_shader_test): by the vertex stage's FOG, or by the pixel's depth under table fog.
      FogInput fog;
      fog.from_generated_vertex_stage = !req_.after_vertex_shader;
      fog.pixel_depth = "fx9_fragcoord.z";
      if (req_.available_varyings && req_.available_varyings->count("FOG0")) {
        for (size_t k = 0; k < ins.size() && fog.varying.empty(); ++k)
          if (ins[k].semantic == "FOG0") fog.varying = "fx9_in" + std::to_string(k);
        if (fog.varying.empty()) {
          params.push_back("in float4 fx9_fog : FOG0");
          fog.varying = "fx9_fog";
        }
      } else if (!uses_table_fog(fx_, *req_.pass, req_.values)) {
        diags_.warning(req_.pass_loc, "the pass turns fog on but its vertex shader writes no FOG: D3D9 "
                                      "drivers fog every pixel fully (the fog register reads 0)");
      }
      if (fogs_by_pixel_depth(fx_, *req_.pass, req_.values, fog) && !fragcoord) {
        fragcoord = true;
        params.push_back("in float4 fx9_fragcoord : SV_Position");
      }
      post.push_back(fog_blend(fx_, *req_.pass, req_.values, fog, "fx9_color0"));
    }
    if (!vertex() && has_color0 && opt_.alpha_test)
      post.push_back("if (!fx9_alpha_pass(fx9_color0.a)) discard;");

    std::string call = emitted_name(fn.name) + "(";
    for (size_t i = 0; i < call_args.size(); ++i) call += (i ? ", " : "") + call_args[i];
    call += ");";
    if (fn.return_type.base != BaseType::Void) {
      pre.push_back(spell_tokens(fx_, fn.return_type_tokens) + " fx9_ret;");
      call = "fx9_ret = " + call;
    }
    w_.line("void fx9_entry(", at);
    for (size_t i = 0; i < params.size(); ++i)
      w_.line("    " + params[i] + (i + 1 < params.size() ? "," : ""), at);
    w_.line(") {", at);
    for (const std::string& s : pre) w_.line("  " + s, at);
    w_.line("  " + call, req_.compile->name_loc);
    for (const std::string& s : post) w_.line("  " + s, at);
    w_.line("}", at);
  }

  // D3D9's fixed-function vertex (transform and lighting) or pixel (texture stages) pipeline,
  // from the pass's states: see fixed_function.h.
  void fixed_function_stage(bool vertex_stage) {
    assert(req_.pass && "the translator names the pass of a generated stage");
    FixedFunctionRequest rq;
    rq.effect = &fx_;
    rq.pass = req_.pass;
    rq.values = req_.values;
    rq.pixel_offset = opt_.d3d9_pixel_offset;
    rq.alpha_test = opt_.alpha_test;
    rq.transformed_by_fixed_function = req_.fixed_function_transform;
    rq.after_vertex_shader = req_.after_vertex_shader;
    if (req_.available_varyings) rq.varyings = *req_.available_varyings;
    rq.outputs = req_.fixed_function_outputs;
    std::vector<std::string> lines = vertex_stage ? fixed_function_vertex_stage(rq, diags_)
                                                  : fixed_function_pixel_stage(rq, diags_);
    for (const std::string& l : lines) w_.line(l, req_.pass_loc);
  }

  // D3D9 feeds a pass without a vertex shader pre-transformed vertices (D3DFVF_XYZRHW): screen
  // pixels with integer pixel centres, z in 0..1, and 1/w.
  void generated_vertex_stage() {
    SourceLoc at = req_.pass_loc;
    std::vector<std::string> params = {"in float4 fx9_xyzrhw : POSITION0"};
    std::vector<std::string> body;
    size_t k = 0;
    for (const std::string& sem : req_.passthrough_semantics) {
      // DEPTH0 is an ordinary varying between the stages (a pixel shader may read it).
      if (is_system_semantic(sem) && sem != "DEPTH0") continue;
      if (sem == "FOG0" && req_.pass) {
        // Pre-transformed vertices carry no fog coordinate: D3D9 fogs them by their z with a
        // table fog mode, else by the specular colour's alpha (Wine's fog_test).
        std::string value = "fx9_xyzrhw.z";
        if (!uses_table_fog(fx_, *req_.pass, req_.values)) {
          // The passed-through COLOR1 input when there is one (its fx9_inN), else one of its own.
          size_t n = 0;
          value.clear();
          for (const std::string& other : req_.passthrough_semantics) {
            if (other == "COLOR1") value = "fx9_in" + std::to_string(n) + ".a";
            if (!is_system_semantic(other) || other == "DEPTH0") ++n;
          }
          if (value.empty()) {
            value = "fx9_fogspecular.a";
            params.push_back("in float4 fx9_fogspecular : COLOR1");
          }
        }
        params.push_back("out float4 fx9_out" + std::to_string(k) + " : FOG0");
        body.push_back("fx9_out" + std::to_string(k) + " = float4(" + value + ", 0.0, 0.0, 0.0);");
        ++k;
        continue;
      }
      params.push_back("in float4 fx9_in" + std::to_string(k) + " : " + sem);
      params.push_back("out float4 fx9_out" + std::to_string(k) + " : " + sem);
      body.push_back("fx9_out" + std::to_string(k) + " = fx9_in" + std::to_string(k) + ";");
      ++k;
    }
    params.push_back("out float4 fx9_position : SV_Position");
    w_.line("void fx9_entry(", at);
    for (size_t i = 0; i < params.size(); ++i)
      w_.line("    " + params[i] + (i + 1 < params.size() ? "," : ""), at);
    w_.line(") {", at);
    w_.line("  float w = fx9_xyzrhw.w != 0.0 ? 1.0 / fx9_xyzrhw.w : 1.0;", at);
    w_.line("  float2 ndc = float2((fx9_xyzrhw.x + 0.5) * 2.0 * fx9_RenderTargetSize.z - 1.0,", at);
    w_.line(
        "                      1.0 - (fx9_xyzrhw.y + 0.5 - 1.0 / 128.0) * 2.0 * "
        "fx9_RenderTargetSize.w);",
        at);
    w_.line("  fx9_position = float4(ndc * w, fx9_xyzrhw.z * w, w);", at);
    for (const std::string& s : body) w_.line("  " + s, at);
    w_.line("}", at);
  }

  const Effect& fx_;
  const StageRequest& req_;
  const TranslateOptions& opt_;
  Diagnostics& diags_;
  HlslWriter w_;
  std::set<std::string> reached_;
  std::set<std::string> samplers_;
  int skip_ = 0;
  bool uses_objects_ = false;
  std::set<std::string> helpers_used_;  // kIntrinsicHelpers the reachable code calls
  std::set<std::string> size_uniforms_;
  std::map<uint32_t, std::string> object_closes_;  // token index of a call's ')' -> its text
  std::map<uint32_t, std::string> inserts_;        // token index -> text written before it
  std::map<uint32_t, std::string> renames_;        // token index -> text written instead
  std::set<uint32_t> dropped_;                     // token indices not written (hoisted)
  std::set<std::pair<uint32_t, uint32_t>> matrix_lerps_;  // rows, cols of lerped matrices
  std::set<std::string> split_arrays_;                    // constant arrays declared in chunks
  int swizzle_temps_ = 0;
};

bool flatten(const Effect& fx, const Type& type, const std::string& path,
             const std::string& display, const std::string& semantic,
             const std::vector<std::string>& modifiers, const std::vector<uint32_t>& array_dims,
             SourceLoc loc, const std::string& what, std::vector<InterfaceLeaf>& out,
             Diagnostics& diags, int depth) {
  if (depth > 8) {
    diags.error(loc, "structs nested too deeply in the interface of " + what);
    return false;
  }
  if (type.base == BaseType::Struct && semantic.empty()) {
    const Struct* s = fx.find_struct(type.name);
    if (!s) {
      diags.error(loc, "unknown struct '" + type.name + "'");
      return false;
    }
    bool ok = true;
    for (const StructMember& m : s->members)
      ok = flatten(fx, m.type, path + "." + m.name, display + "." + m.name, m.semantic, m.modifiers,
                   m.array_dims, m.loc, what, out, diags, depth + 1) &&
           ok;
    return ok;
  }
  if (semantic.empty()) {
    diags.error(loc, display + " in the interface of " + what + " has no semantic");
    return false;
  }
  if (!type.is_numeric()) {
    diags.error(loc, "a shader input or output must be numeric, not '" + type.name + "'");
    return false;
  }
  // TEXCOORD0_centroid (ps_2_0 and later) is the varying TEXCOORD0 sampled at the centroid:
  // the vertex shader writes plain TEXCOORD0.
  std::string plain = semantic;
  std::vector<std::string> mods = modifiers;
  constexpr std::string_view kCentroid = "_centroid";
  if (plain.size() > kCentroid.size() &&
      iequals(plain.substr(plain.size() - kCentroid.size()), std::string(kCentroid))) {
    plain.resize(plain.size() - kCentroid.size());
    mods.push_back("centroid");
  }
  // Arrays and matrices span consecutive registers: float2 t[4] : TEXCOORD0 is TEXCOORD0..3,
  // float3x3 m : TEXCOORD3 is TEXCOORD3..5 (a column each, or a row each when row_major).
  std::string base = normalize_semantic(plain);
  size_t digits = base.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(base[digits - 1]))) --digits;
  auto semantic_index = parse_bounded_uint(base.substr(digits), 31);
  if (!semantic_index) {
    diags.error(loc, "semantic '" + semantic + "' has an index past 31");
    return false;
  }
  uint32_t first = *semantic_index;
  base.resize(digits);
  if (base == "POSITION" || base == "VPOS" || base == "VFACE" || base == "DEPTH" ||
      base == "PSIZE") {
    if (!array_dims.empty() || type.is_matrix) {
      diags.error(loc, "'" + semantic + "' cannot hold an array or a matrix");
      return false;
    }
  }
  uint32_t elements = 1;
  for (uint32_t d : array_dims) elements *= d;
  bool row_major = std::find(mods.begin(), mods.end(), "row_major") != mods.end();
  uint32_t registers = !type.is_matrix ? 1 : row_major ? type.rows : type.cols;
  if (first + elements * registers > 32) {
    diags.error(loc, "'" + semantic + "' spans " + std::to_string(elements * registers) +
                         " registers, past " + base + "31");
    return false;
  }
  uint32_t index = first;
  for (uint32_t e = 0; e < elements; ++e) {
    std::string element = path;
    for (size_t d = 0, rest = e; d < array_dims.size(); ++d) {
      size_t stride = 1;
      for (size_t k = d + 1; k < array_dims.size(); ++k) stride *= array_dims[k];
      element += "[" + std::to_string(rest / stride) + "]";
      rest %= stride;
    }
    for (uint32_t r = 0; r < registers; ++r) {
      InterfaceLeaf leaf{element, type, base + std::to_string(index++), mods, loc, {}};
      if (type.is_matrix) {
        leaf.type.is_matrix = false;
        leaf.type.rows = 1;
        leaf.type.cols = row_major ? type.cols : type.rows;
        leaf.type.name = float_type(leaf.type.cols);
        if (row_major) {
          leaf.path += "[" + std::to_string(r) + "]";
        } else {
          for (uint32_t c = 0; c < type.rows; ++c)
            leaf.elements.push_back(element + "[" + std::to_string(c) + "][" + std::to_string(r) +
                                    "]");
        }
      }
      out.push_back(std::move(leaf));
    }
  }
  return true;
}

}  // namespace

std::string normalize_semantic(const std::string& semantic) {
  std::string s;
  for (char c : semantic) s += char(std::toupper(static_cast<unsigned char>(c)));
  size_t d = s.size();
  while (d > 0 && std::isdigit(static_cast<unsigned char>(s[d - 1]))) --d;
  std::string base = s.substr(0, d), index = d < s.size() ? s.substr(d) : "0";
  if (base == "SV_TARGET" || base == "COLOR")
    base = "COLOR";
  else if (base == "SV_POSITION")
    base = "POSITION";
  else if (base == "SV_DEPTH")
    base = "DEPTH";
  else if (base == "SV_ISFRONTFACE")
    base = "VFACE";
  return base + index;
}

SourceLoc LineMap::locate(uint32_t line, const std::string& token) const {
  if (line == 0 || line > lines.size()) return {};
  const Line& l = lines[line - 1];
  if (!token.empty())
    for (size_t i = 0; i < l.spellings.size(); ++i)
      if (l.spellings[i] == token) return l.columns[i].second;
  return l.origin;
}

const Function* compile_target(const Effect& effect, const Expr& compile) {
  const Function* def = nullptr;
  for (const Function* f : effect.find_functions(compile.name))
    if (f->is_definition) def = f;
  return def;
}

bool entry_interface(const Effect& fx, const Function& fn, bool outputs,
                     std::vector<InterfaceLeaf>& leaves, Diagnostics& diags) {
  bool ok = true;
  std::string what = "'" + fn.name + "'";
  for (size_t i = 0; i < fn.params.size(); ++i) {
    const Param& p = fn.params[i];
    if (p.is_uniform()) continue;
    bool is_out = p.is_out();
    bool is_in = !is_out ||
                 std::find(p.qualifiers.begin(), p.qualifiers.end(), "inout") != p.qualifiers.end();
    if (outputs ? !is_out : !is_in) continue;
    if (p.type.base == BaseType::Sampler) {
      diags.error(p.loc, "sampler parameter '" + p.name + "' of entry point " + what +
                             " must be 'uniform'");
      ok = false;
      continue;
    }
    ok = flatten(fx, p.type, "fx9_p" + std::to_string(i), "parameter '" + p.name + "'", p.semantic,
                 p.qualifiers, p.array_dims, p.loc, what, leaves, diags, 0) &&
         ok;
  }
  // A semantic on a function returning a struct (PSOut f(VSOut i) : COLOR0) is ignored by fxc:
  // the members' semantics are the outputs.
  if (outputs && fn.return_type.base != BaseType::Void)
    ok = flatten(fx, fn.return_type, "fx9_ret", "the return value",
                 fn.return_type.base == BaseType::Struct ? "" : fn.return_semantic, {}, {},
                 fn.loc, what, leaves, diags, 0) &&
         ok;
  return ok;
}

std::optional<StageSource> emit_stage_hlsl(const Effect& effect, const StageRequest& request,
                                           const TranslateOptions& options, Diagnostics& diags) {
  return Emitter(effect, request, options, diags).run();
}

}  // namespace fx
