#include "runtime/effect.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>

#include "d3d9_decode.h"
#include "draw_call.h"
#include "fx/states.h"
#include "fx/validate.h"
#include "parameter_store.h"
#include "sampler_binding.h"

namespace rt {

namespace {

constexpr Handle kTechniqueBase = 1 << 20;
constexpr Handle kPassBase = 2 << 20;

// Whether an expression reads an effect parameter (not only literals and enum names).
bool names_a_parameter(const fx::Effect& fx, const fx::Expr& e) {
  if (e.kind == fx::Expr::Kind::Name && fx.find_variable(e.text)) return true;
  for (const auto& c : e.children)
    if (c && names_a_parameter(fx, *c)) return true;
  return false;
}

}  // namespace

struct Effect::Impl {
  struct Program {
    GLuint program = 0;
    const fx::PassProgram* source = nullptr;  // owned by `translations` or the compiled effect
    std::vector<uint8_t> vs_block, ps_block;  // committed parameter values
  };

  struct GlPass {
    size_t technique = 0, pass = 0;
    std::map<std::string, Program> programs;  // by the GLSL pair
    Program* current = nullptr;
    std::vector<std::unique_ptr<fx::PassProgram>>
        translations;  // retranslated for shader-array indices
    bool shader_depends_on_parameters = false;
    std::map<std::string, Program*> by_choice;  // shader-array elements chosen -> program
    std::string error;
  };

  std::unique_ptr<SamplerBinder> samplers;  // a GL sampler object per effect sampler
  std::vector<GlPass> passes;               // technique-major
  std::vector<size_t> technique_first_pass;
  GLuint ubo[2] = {0, 0};
  std::optional<RenderStates> saved;
  std::optional<GlState> application_gl;  // the application's GL state, between Begin and End
  SamplerOverrides pass_sampler_overrides;
  uint64_t commit_stamp = 0;  // the renderer stamp of the last commit (device constants after it win)
  std::vector<std::pair<GLuint, PassTiming>> queries;
};

// ---------------------------------------------------------------------------------------------
// Creation

Effect::Effect(Renderer& renderer) : renderer_(renderer), impl_(std::make_unique<Impl>()) {}

Effect::~Effect() {
  const Gl& g = renderer_.gl();
  if (begun_) give_back_gl();  // destroyed between Begin and End
  auto kept = renderer_.keep_application_state();
  for (auto& pass : impl_->passes)
    for (auto& [key, prog] : pass.programs)
      if (prog.program) g.DeleteProgram(prog.program);
  impl_->samplers.reset();
  g.DeleteBuffers(2, impl_->ubo);
  for (auto& q : impl_->queries) g.DeleteQueries(1, &q.first);
}

// Shared by both constructors: takes the compile result, sets up GL objects; false with
// `errors` when the effect cannot be used.
bool Effect::adopt(std::unique_ptr<fx::CompiledEffect> compiled, std::string& errors,
                   EffectPool* pool) {
  compiled_ = std::move(compiled);
  errors = compiled_->format_diagnostics();
  if (!compiled_->ok()) return false;
  std::string why = init_impl(pool);
  if (why.empty()) return true;
  errors += "fx9: error: " + why + "\n";
  return false;
}

std::unique_ptr<Effect> Effect::create_from_file(Renderer& renderer, const std::string& path,
                                                 const fx::CompileOptions& options,
                                                 std::string& errors, EffectPool* pool) {
  auto e = std::unique_ptr<Effect>(new Effect(renderer));
  return e->adopt(fx::compile_effect_file(path, options), errors, pool) ? std::move(e) : nullptr;
}

std::unique_ptr<Effect> Effect::create_from_memory(Renderer& renderer, const std::string& name,
                                                   const std::string& text,
                                                   const fx::CompileOptions& options,
                                                   std::string& errors, EffectPool* pool) {
  auto e = std::unique_ptr<Effect>(new Effect(renderer));
  return e->adopt(fx::compile_effect_source(name, text, options), errors, pool) ? std::move(e)
                                                                                : nullptr;
}

std::string Effect::init_impl(EffectPool* pool) {
  const fx::Effect& fx = *compiled_->effect;
  const Gl& g = renderer_.gl();
  build_parameters(fx);
  if (pool) {
    std::string why = join_pool(*pool);
    if (!why.empty()) return why;
  }
  impl_->samplers = std::make_unique<SamplerBinder>(g);
  impl_->samplers->create(fx);
  g.GenBuffers(2, impl_->ubo);
  for (size_t t = 0; t < compiled_->techniques.size(); ++t) {
    impl_->technique_first_pass.push_back(impl_->passes.size());
    for (size_t p = 0; p < compiled_->techniques[t].passes.size(); ++p) {
      Impl::GlPass gp;
      gp.technique = t;
      gp.pass = p;
      for (const fx::StateAssignment& s : fx.techniques[t].passes[p].states) {
        if ((fx::iequals(s.name, "VertexShader") || fx::iequals(s.name, "PixelShader")) &&
            s.value->kind == fx::Expr::Kind::Index)
          gp.shader_depends_on_parameters = true;
        // ColorOp[0] = <op>: the fixed-function code follows the parameter.
        if (fx::selects_fixed_function_code(s.name) && names_a_parameter(fx, *s.value))
          gp.shader_depends_on_parameters = true;
      }
      impl_->passes.push_back(std::move(gp));
    }
  }
  if (!compiled_->techniques.empty()) current_technique_ = kTechniqueBase;
  std::string errors = take_gl_errors(g);
  return errors.empty() ? "" : "creating the effect's GL objects failed: " + errors;
}

// ---------------------------------------------------------------------------------------------
// Techniques

size_t Effect::technique_count() const {
  return compiled_->techniques.size();
}

Handle Effect::technique(uint32_t index) const {
  return index < technique_count() ? kTechniqueBase + Handle(index) : kNoHandle;
}

Handle Effect::technique_by_name(const std::string& name) const {
  for (size_t i = 0; i < technique_count(); ++i)
    if (compiled_->techniques[i].name == name) return kTechniqueBase + Handle(i);
  return kNoHandle;
}

std::string Effect::technique_name(Handle t) const {
  size_t i = size_t(t - kTechniqueBase);
  return t >= kTechniqueBase && i < technique_count() ? compiled_->techniques[i].name : "";
}

Status Effect::set_technique(Handle t) {
  if (t < kTechniqueBase || size_t(t - kTechniqueBase) >= technique_count())
    return Status::fail("SetTechnique: not a technique handle");
  if (begun_) return Status::fail("SetTechnique: invalid call between Begin and End");
  current_technique_ = t;
  return Status::success();
}

Handle Effect::pass(Handle t, uint32_t index) const {
  size_t ti = size_t(t - kTechniqueBase);
  if (t < kTechniqueBase || ti >= technique_count() ||
      index >= compiled_->techniques[ti].passes.size())
    return kNoHandle;
  return kPassBase + Handle(ti * 1024 + index);
}

Handle Effect::pass_by_name(Handle t, const std::string& name) const {
  size_t ti = size_t(t - kTechniqueBase);
  if (t < kTechniqueBase || ti >= technique_count()) return kNoHandle;
  const auto& passes = compiled_->effect->techniques[ti].passes;
  for (size_t p = 0; p < passes.size(); ++p)
    if (passes[p].name == name) return kPassBase + Handle(ti * 1024 + p);
  return kNoHandle;
}

Status Effect::validate_technique(Handle t) {
  size_t ti = size_t(t - kTechniqueBase);
  if (t < kTechniqueBase || ti >= technique_count())
    return Status::fail("ValidateTechnique: not a technique handle");
  const fx::TechniqueResult& tr = compiled_->techniques[ti];
  if (!tr.valid) return Status::fail("technique '" + tr.name + "' did not translate");
  for (size_t p = 0; p < tr.passes.size(); ++p) {
    Status s = link_pass(impl_->technique_first_pass[ti] + p);
    if (!s) return s;
  }
  return Status::success();
}

Handle Effect::find_next_valid_technique(Handle after) {
  size_t start = after == kNoHandle ? 0 : size_t(after - kTechniqueBase) + 1;
  for (size_t i = start; i < technique_count(); ++i)
    if (validate_technique(kTechniqueBase + Handle(i))) return kTechniqueBase + Handle(i);
  return kNoHandle;
}

// ---------------------------------------------------------------------------------------------
// Parameters

std::optional<AnnotationValue> Effect::annotation(Handle object, const std::string& name) const {
  const fx::Effect& fx = *compiled_->effect;
  const std::vector<fx::Annotation>* list = nullptr;
  if (object >= kPassBase) {
    size_t t = size_t(object - kPassBase) / 1024, p = size_t(object - kPassBase) % 1024;
    if (t < fx.techniques.size() && p < fx.techniques[t].passes.size())
      list = &fx.techniques[t].passes[p].annotations;
  } else if (object >= kTechniqueBase) {
    size_t t = size_t(object - kTechniqueBase);
    if (t < fx.techniques.size()) list = &fx.techniques[t].annotations;
  } else {
    return Parameters::annotation(object, name);
  }
  if (list)
    for (const fx::Annotation& a : *list)
      if (a.name == name) return annotation_value(fx, a);
  return std::nullopt;
}

std::optional<double> Effect::current_value(const std::string& name) const {
  return store().current_value(name);
}

// ---------------------------------------------------------------------------------------------
// Programs

Status Effect::link_pass(size_t index) {
  Impl::GlPass& gp = impl_->passes.at(index);
  const std::string where = "technique '" + compiled_->techniques[gp.technique].name + "', pass " +
                            std::to_string(gp.pass);
  if (gp.shader_depends_on_parameters) {
    // VertexShader = (vs[NumBones - 1]): the element follows the parameters' current values.
    // The elements chosen are the key: a choice seen before reuses its program untranslated.
    std::string choice;
    fx::ValueLookup lookup = [this](const std::string& n) { return current_value(n); };
    for (const fx::StateAssignment& s : compiled_->effect->techniques[gp.technique].passes[gp.pass].states) {
      if ((fx::iequals(s.name, "VertexShader") || fx::iequals(s.name, "PixelShader")) &&
          s.value->kind == fx::Expr::Kind::Index && s.value->children.size() == 2) {
        auto ix = fx::eval_number(*compiled_->effect, *s.value->children[1], nullptr, &lookup);
        choice += (ix ? std::to_string(int64_t(*ix)) : std::string("?")) + ",";
      }
      if (fx::selects_fixed_function_code(s.name) && names_a_parameter(*compiled_->effect, *s.value)) {
        auto v = fx::eval_number(*compiled_->effect, *s.value, fx::find_pass_state(s.name), &lookup);
        choice += s.name + "=" + (v ? std::to_string(int64_t(*v)) : std::string("?")) + ",";
      }
    }
    if (auto known = gp.by_choice.find(choice); known != gp.by_choice.end()) {
      gp.current = known->second;
      return Status::success();
    }
    Status linked = link_translated(index, where);
    if (linked) gp.by_choice[choice] = gp.current;
    return linked;
  }
  const auto& slot = compiled_->techniques[gp.technique].passes[gp.pass];
  if (!slot) return Status::fail(where + " was not translated");
  return link_program(index, &*slot, where);
}

Status Effect::link_translated(size_t index, const std::string& where) {
  Impl::GlPass& gp = impl_->passes.at(index);
  fx::TranslateOptions opts;
  opts.parameter_value = [this](const std::string& n) { return current_value(n); };
  fx::Diagnostics diags;
  auto prog = fx::translate_pass(*compiled_->effect, gp.technique, gp.pass, opts, diags);
  if (!prog) return Status::fail(where + ": " + diags.format(&compiled_->sources, false));
  gp.translations.push_back(std::make_unique<fx::PassProgram>(std::move(*prog)));
  return link_program(index, gp.translations.back().get(), where);
}

Status Effect::link_program(size_t index, const fx::PassProgram* source,
                            const std::string& where) {
  Impl::GlPass& gp = impl_->passes.at(index);
  std::string key = source->vertex.glsl + "\x1f" + source->pixel.glsl;
  auto it = gp.programs.find(key);
  if (it == gp.programs.end()) {
    Impl::Program prog;
    prog.source = source;
    std::string err =
        compile_and_link(renderer_.gl(), source->vertex.glsl, source->pixel.glsl, prog.program);
    if (!err.empty()) return Status::fail(where + ": the GL driver rejected the program: " + err);
    it = gp.programs.emplace(key, std::move(prog)).first;
  } else if (gp.translations.size() > 1) {
    gp.translations.pop_back();  // the program for these GLSL sources already exists
  }
  gp.current = &it->second;
  return Status::success();
}

// ---------------------------------------------------------------------------------------------
// Begin / passes / End

Status Effect::begin(uint32_t* passes, uint32_t flags) {
  if (begun_) return Status::fail("Begin: invalid call, Begin was already called (End first)");
  if (current_technique_ == kNoHandle) return Status::fail("Begin: the effect has no technique");
  begun_ = true;
  begin_flags_ = flags;
  if (!(flags & kDoNotSaveState))
    impl_->saved = renderer_.states();
  else
    impl_->saved.reset();
  if (!renderer_.device().owns_context()) {
    // The application's context: its GL state comes back in End; fx9's is set again now.
    impl_->application_gl.reset();
    if (!(flags & kDoNotSaveState)) impl_->application_gl = capture_gl_state(renderer_.gl());
    renderer_.reclaim_gl();
    renderer_.hold_gl(true);
  }
  if (passes)
    *passes =
        uint32_t(compiled_->techniques[size_t(current_technique_ - kTechniqueBase)].passes.size());
  return Status::success();
}

Status Effect::begin_pass(uint32_t pass) {
  if (!begun_) return Status::fail("BeginPass: invalid call outside Begin/End");
  if (in_pass_)
    return Status::fail("BeginPass: invalid call, pass " + std::to_string(current_pass_) +
                        " is active (EndPass first)");
  size_t t = size_t(current_technique_ - kTechniqueBase);
  if (pass >= compiled_->techniques[t].passes.size())
    return Status::fail("BeginPass: technique '" + compiled_->techniques[t].name + "' has " +
                        std::to_string(compiled_->techniques[t].passes.size()) + " passes; " +
                        std::to_string(pass) + " requested");
  size_t index = impl_->technique_first_pass[t] + pass;
  Status s = link_pass(index);
  if (!s) return s;
  in_pass_ = true;
  current_pass_ = int32_t(pass);
  if (timing_) {
    GLuint q = 0;
    renderer_.gl().GenQueries(1, &q);
    renderer_.gl().BeginQuery(GL_TIME_ELAPSED, q);
    const fx::Technique& tech = compiled_->effect->techniques[t];
    impl_->queries.push_back(
        {q,
         {tech.name, tech.passes[pass].name.empty() ? std::to_string(pass) : tech.passes[pass].name,
          0}});
  }
  return commit_changes();
}

Status Effect::commit_changes() {
  if (!in_pass_) return Status::fail("CommitChanges: invalid call outside BeginPass/EndPass");
  Impl::GlPass& gp =
      impl_->passes[impl_->technique_first_pass[size_t(current_technique_ - kTechniqueBase)] +
                    size_t(current_pass_)];
  if (gp.shader_depends_on_parameters) {
    Status s = link_pass(size_t(&gp - impl_->passes.data()));
    if (!s) return s;
  }
  Impl::Program& prog = *gp.current;
  store().fill_block(prog.source->vertex.reflection, prog.vs_block);
  store().fill_block(prog.source->pixel.reflection, prog.ps_block);
  impl_->commit_stamp = renderer_.next_stamp();
  Status s = apply_pass_states();
  if (!s) return s;
  std::string err = take_gl_errors(renderer_.gl());
  if (!err.empty()) return Status::fail("CommitChanges: " + err);
  return Status::success();
}

Status Effect::end_pass() {
  if (!in_pass_) return Status::fail("EndPass: invalid call without BeginPass");
  if (timing_ && !impl_->queries.empty()) renderer_.gl().EndQuery(GL_TIME_ELAPSED);
  in_pass_ = false;
  current_pass_ = -1;
  return Status::success();
}

Status Effect::end() {
  if (!begun_) return Status::fail("End: invalid call without Begin");
  if (in_pass_)
    return Status::fail("End: invalid call, pass " + std::to_string(current_pass_) +
                        " is active (EndPass first)");
  begun_ = false;
  if (impl_->saved) {
    renderer_.states() = *impl_->saved;
    impl_->saved.reset();
    renderer_.apply_states();
  }
  renderer_.gl().UseProgram(0);
  give_back_gl();
  return Status::success();
}

void Effect::give_back_gl() {
  if (renderer_.device().owns_context()) return;
  renderer_.hold_gl(false);
  if (impl_->application_gl) restore_gl_state(renderer_.gl(), *impl_->application_gl);
  impl_->application_gl.reset();
}

std::vector<PassTiming> Effect::take_timings() {
  std::vector<PassTiming> out;
  for (auto& [q, t] : impl_->queries) {
    GLuint64 ns = 0;
    renderer_.gl().GetQueryObjectui64v(q, GL_QUERY_RESULT, &ns);
    t.milliseconds = double(ns) / 1e6;
    out.push_back(t);
    renderer_.gl().DeleteQueries(1, &q);
  }
  impl_->queries.clear();
  return out;
}

// A render or sampler state's value with the parameters' current values, as D3D9 holds it: a
// DWORD (floats as their bits, float4 colours as a D3DCOLOR).
std::optional<uint32_t> Effect::state_dword(const fx::StateInfo& info,
                                            const fx::StateAssignment& s) const {
  const fx::Effect& fx = *compiled_->effect;
  fx::ValueLookup lookup = [this](const std::string& n) { return current_value(n); };
  if (info.kind == fx::ValueKind::Color &&
      (s.value->kind == fx::Expr::Kind::Call || s.value->kind == fx::Expr::Kind::InitList)) {
    uint32_t c = 0;
    const int shift[4] = {16, 8, 0, 24};
    for (size_t i = 0; i < 4 && i < s.value->children.size(); ++i) {
      auto v = fx::eval_number(fx, *s.value->children[i], nullptr, &lookup);
      c |= uint32_t(std::lround(std::clamp(v.value_or(0.0), 0.0, 1.0) * 255.0)) << shift[i];
    }
    return c;
  }
  auto v = fx::eval_number(fx, *s.value, &info, &lookup);
  if (!v) return std::nullopt;
  return info.kind == fx::ValueKind::Float ? float_bits(float(*v)) : uint32_t(int64_t(*v));
}

std::optional<uint32_t> Effect::pass_state(Handle pass, const std::string& state,
                                           uint32_t index) const {
  if (pass < kPassBase) return std::nullopt;
  const fx::Effect& fx = *compiled_->effect;
  size_t t = size_t(pass - kPassBase) / 1024, p = size_t(pass - kPassBase) % 1024;
  if (t >= fx.techniques.size() || p >= fx.techniques[t].passes.size()) return std::nullopt;
  std::optional<uint32_t> value;
  for (const fx::StateAssignment& s : fx.techniques[t].passes[p].states) {
    const fx::StateInfo* info = fx::find_pass_state(s.name);
    if (!info || !fx::iequals(s.name, state)) continue;
    if (info->cls != fx::StateClass::Render && info->cls != fx::StateClass::Sampler) continue;
    uint32_t at = 0;
    if (s.index)
      if (auto ix = fx::eval_number(fx, *s.index, nullptr)) at = uint32_t(*ix);
    if (at == index) value = state_dword(*info, s);  // the last assignment wins
  }
  return value;
}

namespace {
// Whether `e` names parameter `name` (directly, as an array or struct base, or as <name>).
bool mentions(const fx::Expr& e, const std::string& name) {
  if ((e.kind == fx::Expr::Kind::Name || e.kind == fx::Expr::Kind::Call) && e.text == name)
    return true;
  for (const auto& c : e.children)
    if (c && mentions(*c, name)) return true;
  return false;
}
}  // namespace

bool Effect::is_parameter_used(Handle p, Handle technique) const {
  if (!check_param(p, false) || technique < kTechniqueBase || technique >= kPassBase) return false;
  size_t t = size_t(technique - kTechniqueBase);
  const fx::Effect& fx = *compiled_->effect;
  if (t >= fx.techniques.size()) return false;
  while (store().at(p).parent != kNoHandle) p = store().at(p).parent;
  const std::string& name = store().at(p).name;
  // The identifiers the technique's shaders can reach: every function reachable from a compile
  // (through shader variables too), and what the static globals and samplers they read name.
  std::vector<const fx::Expr*> compiles;
  std::function<void(const fx::Expr&)> find_compiles = [&](const fx::Expr& e) {
    if (e.kind == fx::Expr::Kind::Compile) compiles.push_back(&e);
    if (e.kind == fx::Expr::Kind::Name)
      if (const fx::Variable* v = fx.find_variable(e.text))
        if (v->initializer && (v->type.base == fx::BaseType::VertexShader ||
                               v->type.base == fx::BaseType::PixelShader))
          find_compiles(*v->initializer);
    for (const auto& c : e.children)
      if (c) find_compiles(*c);
  };
  for (const fx::Pass& pass : fx.techniques[t].passes)
    for (const fx::StateAssignment& s : pass.states) {
      if (!s.value) continue;
      if (s.value->kind != fx::Expr::Kind::Compile && mentions(*s.value, name)) return true;
      find_compiles(*s.value);
    }
  std::set<std::string> seen;
  std::vector<std::string> todo;
  for (const fx::Expr* c : compiles) {
    if (mentions(*c, name)) return true;  // a compile argument
    todo.push_back(c->name);
  }
  while (!todo.empty()) {
    std::string id = todo.back();
    todo.pop_back();
    if (!seen.insert(id).second) continue;
    if (id == name) return true;
    for (const fx::Function* f : fx.find_functions(id))
      for (const std::string& r : f->referenced) todo.push_back(r);
    if (const fx::Variable* v = fx.find_variable(id)) {
      if (v->is_static() && v->initializer && mentions(*v->initializer, name)) return true;
      if (v->type.base == fx::BaseType::Sampler)
        for (uint32_t k = 0; k < fx::sampler_state_count(*v); ++k)
          if (const fx::Expr* tex = fx::sampler_texture(*v, k))
            if (mentions(*tex, name)) return true;
    }
  }
  return false;
}

// Evaluates one state value with the parameters' current values.
Status Effect::apply_pass_states() {
  const fx::Effect& fx = *compiled_->effect;
  size_t t = size_t(current_technique_ - kTechniqueBase);
  const fx::Pass& pass = fx.techniques[t].passes[size_t(current_pass_)];
  fx::ValueLookup lookup = [this](const std::string& n) { return current_value(n); };
  for (auto& m : impl_->pass_sampler_overrides) m.clear();
  for (const fx::StateAssignment& s : pass.states) {
    const fx::StateInfo* info = fx::find_pass_state(s.name);
    if (!info || info->support != fx::Support::Implemented) continue;
    if (info->cls == fx::StateClass::ShaderConstant) {
      Status st = apply_shader_constant(*info, s);
      if (!st) return Status::fail("pass '" + pass.name + "': " + st.message);
      continue;
    }
    if (info->cls == fx::StateClass::Texture || info->cls == fx::StateClass::SamplerBinding) {
      Status st = apply_stage_binding(*info, s);
      if (!st) return Status::fail("pass '" + pass.name + "': " + st.message);
      continue;
    }
    if (info->cls != fx::StateClass::Render && info->cls != fx::StateClass::Sampler) continue;
    std::optional<uint32_t> evaluated = state_dword(*info, s);
    if (!evaluated)
      return Status::fail("pass '" + pass.name + "': the value of state '" + s.name +
                          "' cannot be evaluated");
    uint32_t value = *evaluated;
    if (info->cls == fx::StateClass::Render) {
      renderer_.states().set(info->d3d_id, value);
    } else {
      uint32_t index = 0;
      if (s.index)
        if (auto ix = fx::eval_number(fx, *s.index, nullptr, &lookup)) index = uint32_t(*ix);
      if (index < impl_->pass_sampler_overrides.size())
        impl_->pass_sampler_overrides[index][info->d3d_id] = value;
    }
  }
  return Status::success();
}

// Texture[n] = <t>; and Sampler[n] = (s); set the device's texture stage n, as D3DX does: what
// samplers bound by register (register(s0), assembly and fixed-function passes) read. A
// sampler's own sampler_state then applies to stage n like the pass's MinFilter[n] = ....
Status Effect::apply_stage_binding(const fx::StateInfo& info, const fx::StateAssignment& s) {
  const fx::Effect& fx = *compiled_->effect;
  fx::ValueLookup lookup = [this](const std::string& n) { return current_value(n); };
  uint32_t stage = 0;
  if (s.index)
    if (auto ix = fx::eval_number(fx, *s.index, nullptr, &lookup)) stage = uint32_t(*ix);
  const fx::Expr* e = s.value.get();
  while (e && e->kind == fx::Expr::Kind::TextureRef) e = e->children[0].get();
  if (!e || e->kind == fx::Expr::Kind::Null) {
    std::string err = renderer_.set_texture(stage, nullptr);
    return err.empty() ? Status::success() : Status::fail(err);
  }
  const fx::Expr* texture = e;
  if (info.cls == fx::StateClass::SamplerBinding) {
    const fx::Variable* v = e->kind == fx::Expr::Kind::Name ? fx.find_variable(e->text) : nullptr;
    if (!v || v->type.base != fx::BaseType::Sampler)
      return Status::fail("state '" + s.name + "': '" + fx::expr_to_hlsl(*e) + "' is not a sampler");
    texture = fx::sampler_texture(*v);
    if (stage < impl_->pass_sampler_overrides.size() && v->initializer &&
        v->initializer->kind == fx::Expr::Kind::SamplerState)
      for (const fx::StateAssignment& a : v->initializer->states) {
        const fx::StateInfo* si = fx::find_sampler_state(a.name);
        if (!si || si->cls != fx::StateClass::Sampler) continue;
        if (auto value = state_dword(*si, a)) impl_->pass_sampler_overrides[stage][si->d3d_id] = *value;
      }
  }
  Texture* tex = nullptr;
  if (texture) {
    Handle h = parameter_by_name(kNoHandle, fx::expr_to_hlsl(*texture));
    if (h != kNoHandle) tex = store().at(h).texture;
  }
  std::string err = renderer_.set_texture(stage, tex);
  return err.empty() ? Status::success() : Status::fail("state '" + s.name + "': " + err);
}

// VertexShaderConstant4[0] = <World>; and friends: registers written on the device, as D3DX
// does, after the effect's own commit, so they win over the parameters bound to those registers.
// A parameter fills registers as its shader reads it: a column_major matrix a column per
// register, a row_major one a row per register, each array element its own register(s).
Status Effect::apply_shader_constant(const fx::StateInfo& info, const fx::StateAssignment& s) {
  const fx::Effect& fx = *compiled_->effect;
  fx::ValueLookup lookup = [this](const std::string& n) { return current_value(n); };
  std::vector<std::array<double, 4>> regs;
  const fx::Expr& e = fx::state_value(info, *s.value);
  Handle h = kNoHandle;
  if (e.kind == fx::Expr::Kind::Name || e.kind == fx::Expr::Kind::Member ||
      e.kind == fx::Expr::Kind::Index)
    h = parameter_by_name(kNoHandle, fx::expr_to_hlsl(e));
  if (h != kNoHandle) {
    const ParameterStore::Param& p = store().at(h);
    if (!p.numeric() || p.type.base == fx::BaseType::Struct)
      return Status::fail("state '" + s.name + "': '" + p.name + "' is not a number, vector or matrix");
    std::vector<double> v = store().load(h);
    uint32_t R = p.type.rows, C = p.type.cols, per = std::max(1u, R * C);
    for (size_t base = 0; base + per <= v.size(); base += per) {
      if (R > 1 && !p.row_major()) {
        for (uint32_t c = 0; c < C; ++c) {
          std::array<double, 4> r{};
          for (uint32_t i = 0; i < R && i < 4; ++i) r[i] = v[base + i * C + c];
          regs.push_back(r);
        }
      } else {
        for (uint32_t i = 0; i < std::max(1u, R); ++i) {
          std::array<double, 4> r{};
          for (uint32_t c = 0; c < C && c < 4; ++c) r[c] = v[base + i * C + c];
          regs.push_back(r);
        }
      }
    }
  } else {
    std::array<double, 4> r{};
    if (e.kind == fx::Expr::Kind::InitList || e.kind == fx::Expr::Kind::Call) {
      for (size_t i = 0; i < 4 && i < e.children.size(); ++i)
        if (auto x = fx::eval_number(fx, *e.children[i], nullptr, &lookup)) r[i] = *x;
    } else if (auto x = fx::eval_number(fx, e, &info, &lookup)) {
      r[0] = *x;
    } else {
      return Status::fail("the value of state '" + s.name + "' cannot be evaluated");
    }
    regs.push_back(r);
  }
  if (uint32_t n = info.d3d_id & fx::kShaderConstantCountMask) regs.resize(n);
  uint32_t start = 0;
  if (s.index)
    if (auto ix = fx::eval_number(fx, *s.index, nullptr, &lookup)) start = uint32_t(*ix);
  ShaderStage stage =
      info.d3d_id & fx::kShaderConstantPixel ? ShaderStage::Pixel : ShaderStage::Vertex;
  std::string err;
  uint32_t count = uint32_t(regs.size());
  if (info.d3d_id & fx::kShaderConstantBool) {
    std::unique_ptr<bool[]> b(new bool[count]);
    for (uint32_t i = 0; i < count; ++i) b[i] = regs[i][0] != 0;
    err = renderer_.set_shader_constant_b(stage, start, b.get(), count);
  } else if (info.d3d_id & fx::kShaderConstantInt) {
    std::vector<int32_t> d;
    for (const auto& r : regs)
      for (double x : r) d.push_back(int32_t(std::lround(x)));
    err = renderer_.set_shader_constant_i(stage, start, d.data(), count);
  } else {
    std::vector<float> d;
    for (const auto& r : regs)
      for (double x : r) d.push_back(float(x));
    err = renderer_.set_shader_constant_f(stage, start, d.data(), count);
  }
  if (!err.empty()) return Status::fail("state '" + s.name + "': " + err);
  return Status::success();
}

Status Effect::draw_quad() {
  return draw(false);
}
Status Effect::draw_clip_quad() {
  return draw(true);
}

bool Effect::pass_has_generated_vertex_stage() const {
  const Impl::GlPass& gp =
      impl_->passes[impl_->technique_first_pass[size_t(current_technique_ - kTechniqueBase)] +
                    size_t(current_pass_)];
  // D3D9's transform stage takes the quad as an application sends one through identity
  // transforms (clip space); only the pre-transformed pass-through takes screen pixels.
  return gp.current && gp.current->source->generated_vertex &&
         !gp.current->source->fixed_function_transform;
}

Status Effect::draw(bool clip_space) {
  if (!in_pass_) return Status::fail("draw: invalid call outside BeginPass/EndPass");
  auto v = quad_vertices(renderer_.viewport(), pass_has_generated_vertex_stage(), clip_space);
  return draw_vertices(v.data(), v.size(), true);
}

Status Effect::draw_vertices(const Vertex* vertices, size_t count, bool strip) {
  return draw_any(vertices, count, strip, nullptr, nullptr);
}

Status Effect::draw_primitive(const std::vector<VertexElement>& layout, const float* data,
                              size_t count, bool strip) {
  for (const VertexElement& e : layout)
    if (e.components < 1 || e.components > 4)
      return Status::fail("draw_primitive: element '" + e.semantic + "' has " +
                          std::to_string(e.components) + " components (1..4)");
  return draw_any(nullptr, count, strip, &layout, data);
}

Status Effect::draw_indexed_primitive(const VertexBuffer& vertices, const IndexBuffer& indices,
                                      uint32_t first_index, uint32_t index_count) {
  if (!in_pass_) return Status::fail("draw_indexed_primitive: invalid call outside BeginPass/EndPass");
  if (!vertices.valid())
    return Status::fail("draw_indexed_primitive: the vertex buffer is not usable: " +
                        vertices.error());
  if (!indices.valid())
    return Status::fail("draw_indexed_primitive: the index buffer is not usable: " +
                        indices.error());
  if (first_index > indices.count())
    return Status::fail("draw_indexed_primitive: first index " + std::to_string(first_index) +
                        " is past the index buffer's " + std::to_string(indices.count()));
  size_t n = index_count == kAllIndices ? indices.count() - first_index : index_count;
  if (n > indices.count() - first_index)
    return Status::fail("draw_indexed_primitive: indices " + std::to_string(first_index) + ".." +
                        std::to_string(first_index + n) + " run past the index buffer's " +
                        std::to_string(indices.count()));
  if (n % 3 != 0)
    return Status::fail("draw_indexed_primitive: " + std::to_string(n) +
                        " indices do not make whole triangles");
  if (indices.count() > 0 && indices.max_index() >= vertices.vertex_count())
    return Status::fail("draw_indexed_primitive: the index buffer refers to vertex " +
                        std::to_string(indices.max_index()) + "; the vertex buffer holds " +
                        std::to_string(vertices.vertex_count()));
  if (n == 0) return Status::success();
  IndexedSource source{&vertices, &indices, first_index, uint32_t(n)};
  return draw_any(nullptr, 0, false, &vertices.layout(), nullptr, &source);
}

std::vector<std::string> Effect::unfed_vertex_inputs(Handle t,
                                                     const std::vector<VertexElement>& layout) {
  size_t ti = size_t(t - kTechniqueBase);
  if (t < kTechniqueBase || ti >= technique_count()) return {};
  std::set<std::string> fed, unfed;
  for (const VertexElement& e : layout) fed.insert(canonical_semantic(e.semantic));
  const fx::TechniqueResult& tr = compiled_->techniques[ti];
  for (size_t p = 0; p < tr.passes.size(); ++p) {
    size_t index = impl_->technique_first_pass[ti] + p;
    const fx::PassProgram* prog = tr.passes[p] ? &*tr.passes[p] : nullptr;
    // A pass whose shader follows the parameters: the program their current values choose.
    if (impl_->passes[index].shader_depends_on_parameters)
      prog = link_pass(index) && impl_->passes[index].current
                 ? impl_->passes[index].current->source
                 : nullptr;
    if (!prog) continue;
    for (const fx::StageInput& in : prog->vertex.reflection.inputs) {
      if (fed.count(in.semantic)) continue;
      if (prog->generated_vertex && (in.semantic == "COLOR0" || in.semantic == "COLOR1")) continue;
      unfed.insert(in.semantic);
    }
  }
  return {unfed.begin(), unfed.end()};
}

Status Effect::draw_any(const Vertex* vertices, size_t count, bool strip,
                        const std::vector<VertexElement>* layout, const float* data,
                        const IndexedSource* indexed) {
  if (!in_pass_) return Status::fail("draw: invalid call outside BeginPass/EndPass");
  Impl::GlPass& gp =
      impl_->passes[impl_->technique_first_pass[size_t(current_technique_ - kTechniqueBase)] +
                    size_t(current_pass_)];
  Impl::Program& prog = *gp.current;
  const fx::Effect& fx = *compiled_->effect;
  StageBinding vs{&prog.source->vertex, &fx, &store(), impl_->samplers.get(),
                  &impl_->pass_sampler_overrides, &prog.vs_block, impl_->commit_stamp};
  StageBinding ps{&prog.source->pixel, &fx, &store(), impl_->samplers.get(),
                  &impl_->pass_sampler_overrides, &prog.ps_block, impl_->commit_stamp};
  std::string err = draw_with(renderer_, prog.program, impl_->ubo, vs, ps,
                              prog.source->generated_vertex, vertices, count, strip, layout,
                              data, indexed);
  if (!err.empty())
    return Status::fail("draw in technique '" + compiled_->techniques[gp.technique].name +
                        "', pass " + std::to_string(gp.pass) + ": " + err);
  return Status::success();
}

}  // namespace rt
