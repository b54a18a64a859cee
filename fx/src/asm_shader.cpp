// The assembly path's entry points: the text reader and the HLSL writer joined (fx/src/asm/),
// and the lowering of an effect's asm blocks into generated functions.
#include "asm_shader.h"

#include <algorithm>
#include <memory>

#include "asm/text_parser.h"
#include "fixed_function.h"
#include "fx/states.h"
#include "fx/validate.h"
#include "load_caches.h"

namespace fx {

std::optional<AsmShader> translate_asm(const std::vector<Token>& tokens, TokenRange range,
                                       const std::string& name, const AsmStageStates* stages,
                                       SourceLoc block_loc, Diagnostics& diags) {
  shader_asm::Program program;
  if (!shader_asm::parse_text(tokens, range, block_loc, diags, program)) return std::nullopt;
  return shader_asm::write_hlsl(program, name, stages, block_loc, diags);
}

std::optional<AsmShader> translate_asm_program(const shader_asm::Program& program,
                                               const std::string& name,
                                               const AsmStageStates* stages, SourceLoc block_loc,
                                               Diagnostics& diags) {
  if (!shader_asm::check_program(program, diags)) return std::nullopt;
  return shader_asm::write_hlsl(program, name, stages, block_loc, diags);
}

namespace {

// Generated HLSL lexed and parsed, its locations still lines of the joined text (loc.line, from
// 1): the caller maps each back to the assembly it came from.
struct GeneratedUnit {
  std::vector<Token> tokens;
  std::vector<Function> functions;
  std::string error;  // the first parse error ("" when it parsed)
};

std::shared_ptr<const GeneratedUnit> parse_generated_text(std::string text) {
  auto unit = std::make_shared<GeneratedUnit>();
  uint32_t line_count = uint32_t(std::count(text.begin(), text.end(), '\n'));
  SourceFile file("<fx9 asm>", std::move(text));
  Diagnostics scratch;
  std::vector<Token> tokens = lex(file, 0, scratch);
  std::vector<Token> kept;
  kept.reserve(tokens.size());
  uint32_t last_line = 0;
  for (Token& tok : tokens) {
    if (tok.kind == TokenKind::End) break;
    uint32_t line = tok.loc.line;
    if (line == 0 || line > line_count) continue;
    tok.line_start = line != last_line;
    // As when each line was lexed alone: a line's first token follows a space only when the
    // line is indented (the newline before it is not one), so the HLSL keeps its spacing.
    if (tok.line_start) tok.space_before = tok.loc.col > 1;
    last_line = line;
    kept.push_back(std::move(tok));
  }
  Diagnostics local;
  std::unique_ptr<Effect> parsed = parse(std::move(kept), local);
  if (local.has_errors()) {
    unit->error = local.list().front().message;
    return unit;
  }
  unit->tokens = std::move(parsed->tokens);
  unit->functions = std::move(parsed->functions);
  return unit;
}

// The same generated text parses the same way: shaders met again (an effect loaded again, the
// same compiled effect in another process stage) reuse their parse, which was most of the cost
// of loading a compiled effect whose stages are cached. Bounded: cleared when full.
LoadCache<std::shared_ptr<const GeneratedUnit>>& generated_parse_cache() {
  using Cache = LoadCache<std::shared_ptr<const GeneratedUnit>>;
  static Cache cache(512, Cache::kUnbounded);
  return cache;
}

std::shared_ptr<const GeneratedUnit> parse_generated(
    const std::vector<std::pair<std::string, SourceLoc>>& lines) {
  std::string text;
  for (const auto& line : lines) text += line.first + "\n";
  if (auto hit = generated_parse_cache().find(text)) return *hit;
  std::shared_ptr<const GeneratedUnit> unit = parse_generated_text(text);
  if (unit->error.empty()) {
    size_t bytes = text.size();
    generated_parse_cache().insert(std::move(text), unit, bytes);
  }
  return unit;
}

void shift(TokenRange& r, uint32_t by) {
  r.begin += by;
  r.end += by;
}

class AsmLowering {
 public:
  AsmLowering(Effect& fx, Diagnostics& d) : fx_(fx), diags_(d) {}

  void run() {
    // lower() adds variables: walk the shader variables by index, holding their expressions.
    size_t n = fx_.variables.size();
    for (size_t i = 0; i < n; ++i) {
      const Variable& v = fx_.variables[i];
      if ((v.type.base != BaseType::VertexShader && v.type.base != BaseType::PixelShader) ||
          !v.initializer)
        continue;
      std::vector<std::pair<Pass*, StateAssignment*>> users = passes_using(v.name);
      const Pass* pass = users.empty() ? nullptr : users[0].first;
      std::vector<Expr*> blocks;
      if (v.initializer->kind == Expr::Kind::Asm) {
        add_pass_variants(*v.initializer, users);
        blocks.push_back(v.initializer.get());
      }
      if (v.initializer->kind == Expr::Kind::InitList)
        for (auto& c : v.initializer->children)
          if (c->kind == Expr::Kind::Asm) blocks.push_back(c.get());
      for (Expr* e : blocks) lower(*e, pass);
    }
    // Each variant lowered once; its passes' states name the generated function.
    for (PerPass& p : per_pass_) {
      lower(*p.block, p.passes[0].first);
      for (size_t k = 1; k < p.passes.size(); ++k)
        p.passes[k].second->value = compile_copy(*p.block);
      p.passes[0].second->value = std::move(p.block);
    }
    // The samplers texture stages read (fixed-function passes and assembly): one per stage a
    // pass binds with Texture[n] or Sampler[n].
    for (const Technique& t : fx_.techniques)
      for (const Pass& p : t.passes)
        for (const StateAssignment& s : p.states) {
          if (!iequals(s.name, "Texture") && !iequals(s.name, "Sampler")) continue;
          uint32_t index = 0;
          if (s.index && !(s.index->kind == Expr::Kind::Int &&
                           (index = parse_bounded_uint(s.index->text, 15, 0).value_or(99)) < 16))
            continue;
          const Expr* e = s.value.get();
          while (e && e->kind == Expr::Kind::TextureRef) e = e->children[0].get();
          TextureDim dim = TextureDim::Tex2D;
          if (e && e->kind == Expr::Kind::Name)
            if (const Variable* v = fx_.find_variable(e->text))
              if (v->type.dim == TextureDim::Cube || v->type.dim == TextureDim::Tex3D) dim = v->type.dim;
          add_stage_sampler(index, dim, s.loc);
        }
    for (Technique& t : fx_.techniques)
      for (Pass& p : t.passes)
        for (StateAssignment& s : p.states)
          if (s.value && s.value->kind == Expr::Kind::Asm) {
            if (!iequals(s.name, "VertexShader") && !iequals(s.name, "PixelShader")) {
              diags_.error(s.value->loc, "an asm block can only be the value of VertexShader or PixelShader");
              continue;
            }
            lower(*s.value, &p);
          }
  }

 private:
  // The passes whose VertexShader/PixelShader state names the shader variable `name` (directly,
  // or an element of it), in order, with that state.
  std::vector<std::pair<Pass*, StateAssignment*>> passes_using(const std::string& name) {
    std::vector<std::pair<Pass*, StateAssignment*>> out;
    for (Technique& t : fx_.techniques)
      for (Pass& p : t.passes)
        for (StateAssignment& s : p.states) {
          const Expr* e = s.value.get();
          if (e && e->kind == Expr::Kind::Index) e = e->children[0].get();
          if (e && e->kind == Expr::Kind::Name && e->text == name) {
            out.push_back({&p, &s});
            break;
          }
        }
    return out;
  }

  // A shader variable's passes whose texture-stage states change its generated code (projected
  // coordinates, bump matrices, texture types) get a function of their own, as D3D9 applies each
  // pass's own states to the one shader object; passes whose code is the same share one. The
  // first pass's code stays the variable's.
  void add_pass_variants(const Expr& block,
                         const std::vector<std::pair<Pass*, StateAssignment*>>& users) {
    if (users.size() < 2) return;
    // The generated lines under a pass's states ("" when the block does not translate: the real
    // lowering reports its errors, once).
    auto code = [&](const Pass& pass) {
      AsmStageStates st = stage_states(pass);
      Diagnostics scratch;
      auto shader =
          translate_asm(fx_.tokens, block.tokens, "fx9asm_probe", &st, block.loc, scratch);
      std::string text;
      if (shader)
        for (const auto& line : shader->lines) text += line.first + "\n";
      return text;
    };
    const std::string first = code(*users[0].first);
    std::vector<std::string> variant_code;  // per_pass_ entries added here, in order
    size_t base = per_pass_.size();
    for (size_t k = 1; k < users.size(); ++k) {
      std::string c = code(*users[k].first);
      if (c == first) continue;
      size_t v = 0;
      while (v < variant_code.size() && variant_code[v] != c) ++v;
      if (v == variant_code.size()) {
        variant_code.push_back(c);
        auto copy = std::make_unique<Expr>();
        copy->kind = Expr::Kind::Asm;
        copy->text = block.text;
        copy->loc = block.loc;
        copy->tokens = block.tokens;
        per_pass_.push_back({std::move(copy), {}});
      }
      per_pass_[base + v].passes.push_back(users[k]);
    }
  }

  // Another reference to a lowered block's `compile <profile> <function>()`.
  static std::unique_ptr<Expr> compile_copy(const Expr& compile) {
    auto e = std::make_unique<Expr>();
    e->kind = compile.kind;
    e->text = compile.text;
    e->name = compile.name;
    e->loc = compile.loc;
    e->name_loc = compile.name_loc;
    return e;
  }

  // The texture-stage states of a pass an assembly shader reads.
  AsmStageStates stage_states(const Pass& pass) const {
    AsmStageStates st;
    for (const StateAssignment& s : pass.states) {
      uint32_t index = 0;
      if (s.index) {
        if (s.index->kind != Expr::Kind::Int) continue;
        index = parse_bounded_uint(s.index->text, 15, 0).value_or(99);
        if (index > 15) continue;
      }
      std::string value = expr_to_hlsl(*s.value);
      static const char* kMat[] = {"BumpEnvMat00", "BumpEnvMat01", "BumpEnvMat10", "BumpEnvMat11"};
      for (int k = 0; k < 4; ++k)
        if (iequals(s.name, kMat[k]) && index < 8) st.bump_env_mat[index][k] = value;
      if (iequals(s.name, "BumpEnvLScale") && index < 8) st.bump_env_lscale[index] = value;
      if (iequals(s.name, "TextureTransformFlags") && index < 8) {
        uint32_t flags = uint32_t(eval_number(fx_, *s.value, find_pass_state(s.name)).value_or(0));
        st.projected[index] = (flags & 256) != 0;
        st.count[index] = flags & 0xff;
      }
      if (iequals(s.name, "BumpEnvLOffset") && index < 8) st.bump_env_loffset[index] = value;
      if (iequals(s.name, "Texture")) {
        const Expr* t = s.value.get();
        if (t->kind == Expr::Kind::TextureRef) t = t->children[0].get();
        if (t->kind == Expr::Kind::Name)
          if (const Variable* v = fx_.find_variable(t->text)) st.texture_dim[index] = v->type.dim;
      }
    }
    return st;
  }

  void lower(Expr& e, const Pass* pass) {
    std::string name = "fx9asm" + std::to_string(counter_++);
    AsmStageStates st;
    if (pass) st = stage_states(*pass);
    auto shader = translate_asm(fx_.tokens, e.tokens, name, pass ? &st : nullptr, e.loc, diags_);
    if (!shader) {
      e.kind = Expr::Kind::Null;  // reported; keeps later stages quiet
      return;
    }
    for (const AsmShader::Uniform& u : shader->uniforms) {
      Variable v;
      v.name = u.name;
      v.type = *builtin_type(u.type);
      v.array_dims = {u.count};
      v.register_binding = u.register_binding;
      v.loc = e.loc;
      add_variable(std::move(v));
    }
    for (const AsmShader::Sampler& s : shader->samplers) add_stage_sampler(s.reg, s.dim, e.loc);
    std::vector<std::pair<std::string, SourceLoc>> lines;
    if (!helpers_added_) {
      helpers_added_ = true;
      size_t at = 0;
      const std::string& h = asm_helper_source();
      while (at < h.size()) {
        size_t nl = h.find('\n', at);
        lines.push_back({h.substr(at, nl - at), e.loc});
        at = nl + 1;
      }
    }
    for (auto& l : shader->lines) lines.push_back(l);
    std::shared_ptr<const GeneratedUnit> unit = parse_generated(lines);
    if (!unit->error.empty()) {
      // A bug in the generator, not the user's: say so at the block.
      diags_.error(e.loc, "internal error: the HLSL generated for this asm block does not parse: " +
                              unit->error);
      e.kind = Expr::Kind::Null;
      return;
    }
    // Each generated line's tokens point at the assembly it came from.
    auto origin = [&](SourceLoc loc) {
      return loc.line >= 1 && loc.line <= lines.size() ? lines[loc.line - 1].second : e.loc;
    };
    uint32_t by = uint32_t(fx_.tokens.size());
    fx_.tokens.reserve(fx_.tokens.size() + unit->tokens.size());
    for (const Token& t : unit->tokens) {
      fx_.tokens.push_back(t);
      fx_.tokens.back().loc = origin(t.loc);
    }
    for (Function f : unit->functions) {
      f.loc = origin(f.loc);
      shift(f.tokens, by);
      shift(f.return_type_tokens, by);
      for (Param& p : f.params) {
        p.loc = origin(p.loc);
        shift(p.type_tokens, by);
        shift(p.default_tokens, by);
      }
      fx_.functions.push_back(std::move(f));
      fx_.items.push_back({Item::Kind::Function, uint32_t(fx_.functions.size() - 1)});
    }
    e.kind = Expr::Kind::Compile;
    e.text = shader->profile;
    e.name = name;
    e.name_loc = e.loc;
    e.children.clear();
  }

  void add_stage_sampler(uint32_t stage, TextureDim dim, SourceLoc loc) {
    std::string name = stage_sampler_name(stage, dim);
    if (fx_.find_variable(name)) return;
    Variable v;
    v.name = name;
    v.type = *builtin_type(std::string("sampler") + texture_dim_suffix(dim));
    v.register_binding = "s" + std::to_string(stage);
    v.loc = loc;
    add_variable(std::move(v));
  }

  void add_variable(Variable v) {
    fx_.variables.push_back(std::move(v));
    fx_.items.push_back({Item::Kind::Variable, uint32_t(fx_.variables.size() - 1)});
  }

  Effect& fx_;
  Diagnostics& diags_;
  int counter_ = 0;
  bool helpers_added_ = false;
  // A copy of a shader variable's asm block lowered under other passes' states, and those
  // passes with the state that names the variable.
  struct PerPass {
    std::unique_ptr<Expr> block;
    std::vector<std::pair<Pass*, StateAssignment*>> passes;
  };
  std::vector<PerPass> per_pass_;
};

}  // namespace

void clear_generated_parse_cache() {
  generated_parse_cache().clear();
}

void lower_asm_shaders(Effect& effect, Diagnostics& diags) {
  AsmLowering(effect, diags).run();
}

}  // namespace fx
