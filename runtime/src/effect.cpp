#include "runtime/effect.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include "d3d9_decode.h"
#include "fx/states.h"
#include "fx/validate.h"

namespace rt {

namespace {

constexpr Handle kTechniqueBase = 1 << 20;
constexpr Handle kPassBase = 2 << 20;

uint32_t float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
float bits_float(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// D3DSAMPLERSTATETYPE ids.
enum : uint32_t {
  SAMP_ADDRESSU = 1,
  SAMP_ADDRESSV,
  SAMP_ADDRESSW,
  SAMP_BORDERCOLOR,
  SAMP_MAGFILTER,
  SAMP_MINFILTER,
  SAMP_MIPFILTER,
  SAMP_MIPMAPLODBIAS,
  SAMP_MAXMIPLEVEL,
  SAMP_MAXANISOTROPY,
  SAMP_SRGBTEXTURE,
  SAMP_COUNT = 14
};
constexpr GLenum kTextureMaxAnisotropy = 0x84FE;  // GL_TEXTURE_MAX_ANISOTROPY(_EXT)
constexpr GLenum kTextureSrgbDecode = 0x8A48;     // GL_TEXTURE_SRGB_DECODE_EXT
constexpr GLenum kDecode = 0x8A49, kSkipDecode = 0x8A4A;

struct SamplerValues {
  std::array<uint32_t, SAMP_COUNT> v{};
  std::array<float, 4> border{0, 0, 0, 0};
  SamplerValues() {
    for (const fx::StateInfo& s : fx::sampler_states()) v[s.d3d_id] = s.default_value;
  }
  bool operator==(const SamplerValues&) const = default;
};

}  // namespace

// register(c4), register(vs, c4), register(ps_3_0, s1): the register class letter and number,
// or nullopt when the binding names another stage or no register.
std::optional<std::pair<char, uint32_t>> parse_register(const std::string& binding,
                                                        ShaderStage stage) {
  size_t comma = binding.rfind(',');
  std::string reg = comma == std::string::npos ? binding : binding.substr(comma + 1);
  if (comma != std::string::npos) {
    char profile = binding[0];
    if ((profile == 'v') != (stage == ShaderStage::Vertex)) return std::nullopt;
  }
  if (reg.size() < 2 || !std::isdigit(static_cast<unsigned char>(reg[1]))) return std::nullopt;
  return std::make_pair(char(std::tolower(static_cast<unsigned char>(reg[0]))),
                        uint32_t(std::strtoul(reg.c_str() + 1, nullptr, 10)));
}

struct Effect::Impl {
  struct Param {
    std::string name, semantic;
    const fx::Variable* var = nullptr;  // the declaration (top level) or null
    const std::vector<fx::Annotation>* annotations = nullptr;
    fx::Type type;
    uint32_t elements = 0;         // array length, 0 when not an array
    uint32_t elem_size = 0;        // 32-bit words per element
    uint32_t offset = 0;           // first word in `values`
    std::vector<Handle> children;  // elements, or struct members
    Handle parent = kNoHandle;
    Texture* texture = nullptr;
    std::string string_value;
    bool is_int() const {
      return type.base == fx::BaseType::Int || type.base == fx::BaseType::Uint ||
             type.base == fx::BaseType::Bool;
    }
    uint32_t words() const { return elem_size * std::max(1u, elements); }
    bool numeric() const { return type.is_numeric() || type.base == fx::BaseType::Struct; }
  };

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
    std::string error;
  };

  std::vector<Param> params;
  std::vector<uint32_t> values;
  std::map<std::string, GLuint> samplers;           // GL sampler object per effect sampler
  std::map<GLuint, SamplerValues> sampler_applied;  // what each GL sampler object holds
  std::vector<GlPass> passes;                       // technique-major
  std::vector<size_t> technique_first_pass;
  GLuint ubo[2] = {0, 0};
  std::optional<RenderStates> saved;
  std::array<std::map<uint32_t, uint32_t>, 16> pass_sampler_overrides;
  uint64_t commit_stamp = 0;  // the renderer stamp of the last commit (device constants after it win)
  std::vector<std::pair<GLuint, PassTiming>> queries;
};

// ---------------------------------------------------------------------------------------------
// Creation

namespace {

void flatten_initializer(const fx::Effect& fx, const fx::Expr& e, std::vector<double>& out) {
  if (e.kind == fx::Expr::Kind::InitList ||
      (e.kind == fx::Expr::Kind::Call && e.name != "cast" && fx::builtin_type(e.text))) {
    for (const auto& c : e.children) flatten_initializer(fx, *c, out);
    return;
  }
  if (auto v = fx::eval_number(fx, e, nullptr)) out.push_back(*v);
}

}  // namespace

Effect::Effect(Renderer& renderer) : renderer_(renderer), impl_(std::make_unique<Impl>()) {}

Effect::~Effect() {
  const Gl& g = renderer_.gl();
  for (auto& pass : impl_->passes)
    for (auto& [key, prog] : pass.programs)
      if (prog.program) g.DeleteProgram(prog.program);
  for (auto& [name, s] : impl_->samplers) g.DeleteSamplers(1, &s);
  g.DeleteBuffers(2, impl_->ubo);
  for (auto& q : impl_->queries) g.DeleteQueries(1, &q.first);
}

// Shared by both constructors: takes the compile result, sets up GL objects; false with
// `errors` when the effect cannot be used.
bool Effect::adopt(std::unique_ptr<fx::CompiledEffect> compiled, std::string& errors) {
  compiled_ = std::move(compiled);
  errors = compiled_->format_diagnostics();
  if (!compiled_->ok()) return false;
  std::string why = init_impl();
  if (why.empty()) return true;
  errors += "fx9: error: " + why + "\n";
  return false;
}

std::unique_ptr<Effect> Effect::create_from_file(Renderer& renderer, const std::string& path,
                                                 const fx::CompileOptions& options,
                                                 std::string& errors) {
  auto e = std::unique_ptr<Effect>(new Effect(renderer));
  return e->adopt(fx::compile_effect_file(path, options), errors) ? std::move(e) : nullptr;
}

std::unique_ptr<Effect> Effect::create_from_memory(Renderer& renderer, const std::string& name,
                                                   const std::string& text,
                                                   const fx::CompileOptions& options,
                                                   std::string& errors) {
  auto e = std::unique_ptr<Effect>(new Effect(renderer));
  return e->adopt(fx::compile_effect_source(name, text, options), errors) ? std::move(e) : nullptr;
}

Handle Effect::add_param(const std::string& name, const fx::Type& type,
                         const std::vector<uint32_t>& dims, Handle parent, uint32_t offset) {
  Handle h = Handle(impl_->params.size());
  impl_->params.emplace_back();
  {
    Impl::Param& p = impl_->params.back();
    p.name = name;
    p.type = type;
    p.parent = parent;
    p.offset = offset;
    p.elements = 1;
    for (uint32_t d : dims) p.elements *= std::max(1u, d);
    if (dims.empty()) p.elements = 0;
  }
  uint32_t elem_size = 0;
  const fx::Struct* st =
      type.base == fx::BaseType::Struct ? compiled_->effect->find_struct(type.name) : nullptr;
  if (type.is_numeric()) elem_size = type.rows * type.cols;
  uint32_t elements = impl_->params[size_t(h)].elements;
  std::vector<Handle> children;
  if (elements > 0) {
    // Elements first so their handles are children of the array; struct elements get members.
    uint32_t one = 0;
    if (st)
      for (const fx::StructMember& m : st->members) {
        uint32_t n = 1;
        for (uint32_t d : m.array_dims) n *= std::max(1u, d);
        one += m.type.rows * m.type.cols * n;
      }
    else
      one = elem_size;
    elem_size = one;
    for (uint32_t i = 0; i < elements; ++i)
      children.push_back(
          add_param(name + "[" + std::to_string(i) + "]", type, {}, h, offset + i * one));
  } else if (st) {
    uint32_t at = offset;
    for (const fx::StructMember& m : st->members) {
      Handle c = add_param(m.name, m.type, m.array_dims, h, at);
      impl_->params[size_t(c)].semantic = m.semantic;
      at += impl_->params[size_t(c)].words();
      children.push_back(c);
    }
    elem_size = at - offset;
  }
  Impl::Param& p = impl_->params[size_t(h)];
  p.elem_size = elem_size;
  p.children = std::move(children);
  return h;
}

std::string Effect::init_impl() {
  const fx::Effect& fx = *compiled_->effect;
  const Gl& g = renderer_.gl();
  uint32_t words = 0;
  for (const fx::Variable& v : fx.variables) {
    if (v.is_static()) continue;
    Handle h = add_param(v.name, v.type, v.array_dims, kNoHandle, words);
    Impl::Param& p = impl_->params[size_t(h)];
    p.var = &v;
    p.semantic = v.semantic;
    p.annotations = &v.annotations;
    words += p.words();
    top_level_.push_back(h);
  }
  impl_->values.assign(words, 0);
  // Defaults from initializers (glslang drops them; D3DX uploads them).
  for (Handle h : top_level_) {
    Impl::Param& p = impl_->params[size_t(h)];
    if (!p.var->initializer) continue;
    if (p.type.base == fx::BaseType::String && p.var->initializer->kind == fx::Expr::Kind::String) {
      p.string_value = p.var->initializer->text;
      continue;
    }
    if (!p.numeric()) continue;
    std::vector<double> init;
    flatten_initializer(fx, *p.var->initializer, init);
    // A scalar initializer of a vector or matrix fills every component (float4 c = 0.5;).
    if (init.size() == 1 && p.words() > 1 && p.var->initializer->kind != fx::Expr::Kind::InitList)
      init.assign(p.words(), init[0]);
    (void)store(h, init);
  }
  for (const fx::Variable& v : fx.variables) {
    if (v.type.base != fx::BaseType::Sampler || v.is_static()) continue;
    GLuint s = 0;
    g.GenSamplers(1, &s);
    impl_->samplers[v.name] = s;
  }
  g.GenBuffers(2, impl_->ubo);
  for (size_t t = 0; t < compiled_->techniques.size(); ++t) {
    impl_->technique_first_pass.push_back(impl_->passes.size());
    for (size_t p = 0; p < compiled_->techniques[t].passes.size(); ++p) {
      Impl::GlPass gp;
      gp.technique = t;
      gp.pass = p;
      for (const fx::StateAssignment& s : fx.techniques[t].passes[p].states)
        if ((fx::iequals(s.name, "VertexShader") || fx::iequals(s.name, "PixelShader")) &&
            s.value->kind == fx::Expr::Kind::Index)
          gp.shader_depends_on_parameters = true;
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

Status Effect::check_param(Handle p, bool numeric) const {
  if (p < 0 || size_t(p) >= impl_->params.size()) return Status::fail("not a parameter handle");
  if (numeric && !impl_->params[size_t(p)].numeric())
    return Status::fail("parameter '" + impl_->params[size_t(p)].name + "' is a " +
                        impl_->params[size_t(p)].type.name + ", not a numeric value");
  return Status::success();
}

Handle Effect::parameter(Handle parent, uint32_t index) const {
  if (parent == kNoHandle) return index < top_level_.size() ? top_level_[index] : kNoHandle;
  if (!check_param(parent, false)) return kNoHandle;
  const auto& c = impl_->params[size_t(parent)].children;
  const auto& par = impl_->params[size_t(parent)];
  if (par.elements > 0) return kNoHandle;  // members only; elements through parameter_element
  return index < c.size() ? c[index] : kNoHandle;
}

Handle Effect::parameter_element(Handle p, uint32_t index) const {
  if (!check_param(p, false)) return kNoHandle;
  const Impl::Param& par = impl_->params[size_t(p)];
  if (par.elements == 0 || index >= par.elements) return kNoHandle;
  return par.children[index];
}

Handle Effect::parameter_by_name(Handle parent, const std::string& name) const {
  Handle cur = parent;
  size_t i = 0;
  while (i < name.size()) {
    size_t j = i;
    while (j < name.size() && name[j] != '.' && name[j] != '[') ++j;
    std::string part = name.substr(i, j - i);
    Handle next = kNoHandle;
    if (cur == kNoHandle) {
      for (Handle h : top_level_)
        if (impl_->params[size_t(h)].name == part) next = h;
    } else {
      const Impl::Param& p = impl_->params[size_t(cur)];
      if (p.elements == 0)
        for (Handle c : p.children)
          if (impl_->params[size_t(c)].name == part) next = c;
    }
    if (next == kNoHandle) return kNoHandle;
    cur = next;
    i = j;
    while (i < name.size() && name[i] == '[') {
      size_t close = name.find(']', i);
      if (close == std::string::npos) return kNoHandle;
      char* end = nullptr;
      long idx = std::strtol(name.c_str() + i + 1, &end, 10);
      if (end != name.c_str() + close || idx < 0) return kNoHandle;
      cur = parameter_element(cur, uint32_t(idx));
      if (cur == kNoHandle) return kNoHandle;
      i = close + 1;
    }
    if (i < name.size() && name[i] == '.') ++i;
  }
  return cur;
}

Handle Effect::parameter_by_semantic(Handle parent, const std::string& semantic) const {
  const std::vector<Handle>* list = &top_level_;
  if (parent != kNoHandle) {
    if (!check_param(parent, false)) return kNoHandle;
    list = &impl_->params[size_t(parent)].children;
  }
  for (Handle h : *list)
    if (fx::iequals(impl_->params[size_t(h)].semantic, semantic)) return h;
  return kNoHandle;
}

Handle Effect::parameter_by_annotation(const std::string& name, const std::string& value) const {
  for (Handle h : top_level_)
    if (auto a = annotation(h, name))
      if (a->string == value) return h;
  return kNoHandle;
}

std::optional<ParameterDesc> Effect::describe(Handle h) const {
  if (!check_param(h, false)) return std::nullopt;
  const Impl::Param& p = impl_->params[size_t(h)];
  ParameterDesc d;
  d.name = p.name;
  d.semantic = p.semantic;
  d.type = p.type.name;
  d.rows = p.type.rows;
  d.columns = p.type.cols;
  d.elements = p.elements;
  if (p.type.base == fx::BaseType::Struct) {
    d.cls = ParameterClass::Struct;
    d.members = p.elements ? 0 : uint32_t(p.children.size());
  } else if (!p.type.is_numeric()) {
    d.cls = ParameterClass::Object;
  } else if (p.type.is_matrix) {
    bool row_major = p.var && std::find(p.var->modifiers.begin(), p.var->modifiers.end(),
                                        "row_major") != p.var->modifiers.end();
    d.cls = row_major ? ParameterClass::MatrixRows : ParameterClass::MatrixColumns;
  } else {
    d.cls = p.type.cols > 1 ? ParameterClass::Vector : ParameterClass::Scalar;
  }
  d.annotations = p.annotations ? uint32_t(p.annotations->size()) : 0;
  return d;
}

std::optional<AnnotationValue> Effect::annotation(Handle object, const std::string& name) const {
  const std::vector<fx::Annotation>* list = nullptr;
  const fx::Effect& fx = *compiled_->effect;
  if (object >= kPassBase) {
    size_t t = size_t(object - kPassBase) / 1024, p = size_t(object - kPassBase) % 1024;
    if (t < fx.techniques.size() && p < fx.techniques[t].passes.size())
      list = &fx.techniques[t].passes[p].annotations;
  } else if (object >= kTechniqueBase) {
    size_t t = size_t(object - kTechniqueBase);
    if (t < fx.techniques.size()) list = &fx.techniques[t].annotations;
  } else if (check_param(object, false)) {
    list = impl_->params[size_t(object)].annotations;
  }
  if (!list) return std::nullopt;
  for (const fx::Annotation& a : *list) {
    if (a.name != name) continue;
    AnnotationValue v;
    v.type = a.type.name;
    if (a.value->kind == fx::Expr::Kind::String) v.string = a.value->text;
    std::vector<double> nums;
    flatten_initializer(fx, *a.value, nums);
    for (double d : nums) v.numbers.push_back(float(d));
    return v;
  }
  return std::nullopt;
}

// Writes values into a parameter with D3DX's conversions (to int by truncation, to bool by
// non-zero); fewer values than the parameter holds leave the rest alone.
Status Effect::store(Handle h, const std::vector<double>& v) {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  size_t n = std::min<size_t>(v.size(), p.words());
  std::function<void(const Impl::Param&, size_t&)> write = [&](const Impl::Param& q, size_t& k) {
    if (q.type.base == fx::BaseType::Struct || q.elements > 0) {
      for (Handle c : q.children) write(impl_->params[size_t(c)], k);
      return;
    }
    for (uint32_t i = 0; i < q.words() && k < n; ++i, ++k) {
      double x = v[k];
      uint32_t& dst = impl_->values[q.offset + i];
      if (q.type.base == fx::BaseType::Bool)
        dst = x != 0 ? 1u : 0u;
      else if (q.is_int())
        dst = uint32_t(int32_t(x));
      else
        dst = float_bits(float(x));
    }
  };
  size_t k = 0;
  write(p, k);
  return Status::success();
}

std::vector<double> Effect::load(Handle h) const {
  std::vector<double> out;
  const Impl::Param& p = impl_->params[size_t(h)];
  std::function<void(const Impl::Param&)> read = [&](const Impl::Param& q) {
    if (q.type.base == fx::BaseType::Struct || q.elements > 0) {
      for (Handle c : q.children) read(impl_->params[size_t(c)]);
      return;
    }
    for (uint32_t i = 0; i < q.words(); ++i) {
      uint32_t w = impl_->values[q.offset + i];
      if (q.type.base == fx::BaseType::Bool)
        out.push_back(w ? 1.0 : 0.0);
      else if (q.is_int())
        out.push_back(double(int32_t(w)));
      else
        out.push_back(double(bits_float(w)));
    }
  };
  read(p);
  return out;
}

// D3DX's conversions, as native d3dx9 answers them (Wine's conformance tests record it):
// SetBool/GetBool, SetInt/GetInt and SetFloat/GetFloat take scalars; SetInt/GetInt on a 3- or
// 4-component float vector and SetVector/GetVector on an int scalar pack a D3DCOLOR
// (0xAARRGGBB in 1/255 steps); SetVector/GetVector take scalars and vectors, not matrices;
// arrays go through the *Array calls, which refuse more values than the parameter holds.
namespace {
constexpr float kColorStep = 255.0f;

uint32_t pack_color(const float* rgba, bool has_alpha) {
  auto q = [](float v) { return uint32_t(std::clamp(v, 0.0f, 1.0f) * kColorStep); };
  return q(rgba[2]) | q(rgba[1]) << 8 | q(rgba[0]) << 16 | (has_alpha ? q(rgba[3]) << 24 : 0u);
}
void unpack_color(uint32_t c, float* rgba, bool has_alpha) {
  rgba[0] = float((c >> 16) & 0xff) / kColorStep;
  rgba[1] = float((c >> 8) & 0xff) / kColorStep;
  rgba[2] = float(c & 0xff) / kColorStep;
  if (has_alpha) rgba[3] = float((c >> 24) & 0xff) / kColorStep;
}

// 0: not numeric or an array; 1: a scalar; 2: a vector; 3: a matrix; 4: a struct.
int shape(const fx::Type& type, uint32_t elements) {
  if (elements) return 0;
  if (type.base == fx::BaseType::Struct) return 4;
  if (!type.is_numeric()) return 0;
  if (type.is_matrix) return 3;
  return type.rows * type.cols == 1 ? 1 : 2;
}
}  // namespace

Status Effect::scalar_param(Handle h, const char* call) const {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  if (shape(p.type, p.elements) != 1)
    return Status::fail(std::string(call) + ": '" + p.name + "' is a " + p.type.name +
                        (p.elements ? " array" : "") + ", not a scalar");
  return s;
}

bool Effect::is_color_vector(Handle h) const {
  const Impl::Param& p = impl_->params[size_t(h)];
  return shape(p.type, p.elements) == 2 && p.type.base == fx::BaseType::Float &&
         (p.type.cols == 3 || p.type.cols == 4);
}

Status Effect::set_bool(Handle p, bool v) {
  Status s = scalar_param(p, "SetBool");
  return s ? store(p, {v ? 1.0 : 0.0}) : s;
}
Status Effect::set_int(Handle p, int v) {
  Status s = check_param(p, true);
  if (s && is_color_vector(p)) {
    const Impl::Param& q = impl_->params[size_t(p)];
    float rgba[4];
    unpack_color(uint32_t(v), rgba, q.type.cols == 4);
    return store(p, std::vector<double>(rgba, rgba + q.type.cols));
  }
  s = scalar_param(p, "SetInt");
  return s ? store(p, {double(v)}) : s;
}
Status Effect::set_float(Handle p, float v) {
  Status s = scalar_param(p, "SetFloat");
  return s ? store(p, {double(v)}) : s;
}
Status Effect::set_vector(Handle h, const std::array<float, 4>& v) {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  int k = shape(p.type, p.elements);
  if (k != 1 && k != 2)
    return Status::fail("SetVector: '" + p.name + "' is a " + p.type.name +
                        (p.elements ? " array" : "") + ", not a scalar or vector");
  if (k == 1 && p.is_int() && p.type.base != fx::BaseType::Bool)
    return store(h, {double(int32_t(pack_color(v.data(), true)))});
  return store(h, std::vector<double>(v.begin(), v.begin() + std::min(4u, p.type.cols)));
}

namespace {
// The rows x cols part of a 4x4 D3DXMATRIX, row by row.
std::vector<double> matrix_part(const float* m, uint32_t rows, uint32_t cols, bool transpose) {
  std::vector<double> out;
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < cols; ++c) out.push_back(transpose ? m[c * 4 + r] : m[r * 4 + c]);
  return out;
}
}  // namespace

Status Effect::set_matrix(Handle h, const float* m) {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  if (!p.type.is_matrix || p.elements)
    return Status::fail("SetMatrix: '" + p.name + "' is not a matrix");
  return store(h, matrix_part(m, p.type.rows, p.type.cols, false));
}

Status Effect::set_matrix_transpose(Handle h, const float* m) {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  if (!p.type.is_matrix || p.elements)
    return Status::fail("SetMatrixTranspose: '" + p.name + "' is not a matrix");
  return store(h, matrix_part(m, p.type.rows, p.type.cols, true));
}

Status Effect::array_param(Handle h, size_t count, const char* call) const {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  if (p.type.base == fx::BaseType::Struct)
    return Status::fail(std::string(call) + ": '" + p.name + "' is a struct; set its members");
  if (count > p.words())
    return Status::fail(std::string(call) + ": '" + p.name + "' holds " +
                        std::to_string(p.words()) + " values, " + std::to_string(count) + " given");
  return s;
}
Status Effect::set_float_array(Handle p, const float* v, size_t count) {
  Status s = array_param(p, count, "SetFloatArray");
  return s ? store(p, std::vector<double>(v, v + count)) : s;
}
Status Effect::set_int_array(Handle p, const int* v, size_t count) {
  Status s = array_param(p, count, "SetIntArray");
  return s ? store(p, std::vector<double>(v, v + count)) : s;
}
Status Effect::set_bool_array(Handle p, const bool* v, size_t count) {
  Status s = array_param(p, count, "SetBoolArray");
  if (!s) return s;
  std::vector<double> d;
  for (size_t i = 0; i < count; ++i) d.push_back(v[i] ? 1.0 : 0.0);
  return store(p, d);
}

Status Effect::set_value(Handle h, const void* data, size_t bytes) {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  // Native takes a buffer at least the parameter's size and copies the parameter's bytes.
  if (bytes < p.words() * 4)
    return Status::fail("SetValue: '" + p.name + "' holds " + std::to_string(p.words() * 4) +
                        " bytes, " + std::to_string(bytes) + " given");
  // Struct members are contiguous in `values`, so the raw layout is the parameter's.
  std::memcpy(&impl_->values[p.offset], data, p.words() * 4);
  return Status::success();
}

Status Effect::set_string(Handle h, const std::string& str) {
  Status s = check_param(h, false);
  if (!s) return s;
  Impl::Param& p = impl_->params[size_t(h)];
  if (p.type.base != fx::BaseType::String)
    return Status::fail("SetString: '" + p.name + "' is not a string");
  p.string_value = str;
  return Status::success();
}

Status Effect::set_texture(Handle h, Texture* texture) {
  Status s = check_param(h, false);
  if (!s) return s;
  Impl::Param& p = impl_->params[size_t(h)];
  if (p.type.base != fx::BaseType::Texture)
    return Status::fail("SetTexture: '" + p.name + "' is not a texture");
  if (texture) {
    fx::TextureDim want = p.type.dim;
    bool ok = want == fx::TextureDim::Any ||
              (want == fx::TextureDim::Tex2D && texture->type() == TextureType::Tex2D) ||
              (want == fx::TextureDim::Cube && texture->type() == TextureType::Cube) ||
              (want == fx::TextureDim::Tex3D && texture->type() == TextureType::Tex3D) ||
              (want == fx::TextureDim::Tex1D && texture->type() == TextureType::Tex2D);
    if (!ok)
      return Status::fail("SetTexture: '" + p.name + "' is a " + p.type.name +
                          "; the texture has another dimension");
  }
  p.texture = texture;
  return Status::success();
}

Status Effect::get_bool(Handle p, bool& v) const {
  Status s = scalar_param(p, "GetBool");
  // Non-zero bits are true: -0.0f too, as native reads the DWORD.
  if (s) v = impl_->values[impl_->params[size_t(p)].offset] != 0;
  return s;
}
Status Effect::get_int(Handle p, int& v) const {
  Status s = check_param(p, true);
  if (s && is_color_vector(p)) {
    const Impl::Param& q = impl_->params[size_t(p)];
    auto d = load(p);
    float rgba[4] = {float(d[0]), float(d[1]), float(d[2]), q.type.cols == 4 ? float(d[3]) : 0.0f};
    v = int32_t(pack_color(rgba, q.type.cols == 4));
    return s;
  }
  s = scalar_param(p, "GetInt");
  if (s) v = int(load(p).at(0));  // a float truncates
  return s;
}
Status Effect::get_float(Handle p, float& v) const {
  Status s = scalar_param(p, "GetFloat");
  if (s) v = float(load(p).at(0));
  return s;
}
Status Effect::get_vector(Handle h, std::array<float, 4>& v) const {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  int k = shape(p.type, p.elements);
  if (k != 1 && k != 2)
    return Status::fail("GetVector: '" + p.name + "' is a " + p.type.name +
                        (p.elements ? " array" : "") + ", not a scalar or vector");
  if (k == 1 && p.is_int() && p.type.base != fx::BaseType::Bool) {
    unpack_color(impl_->values[p.offset], v.data(), true);
    return s;
  }
  // Components past the parameter's are left as the caller had them.
  auto d = load(h);
  for (size_t i = 0; i < 4 && i < d.size(); ++i) v[i] = float(d[i]);
  return s;
}
Status Effect::get_matrix(Handle h, float* m) const {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  if (!p.type.is_matrix) return Status::fail("GetMatrix: '" + p.name + "' is not a matrix");
  auto d = load(h);
  for (int i = 0; i < 16; ++i) m[i] = (i % 5 == 0) ? 1.0f : 0.0f;
  for (uint32_t r = 0; r < p.type.rows; ++r)
    for (uint32_t c = 0; c < p.type.cols; ++c) m[r * 4 + c] = float(d[r * p.type.cols + c]);
  return s;
}
Status Effect::get_matrix_transpose(Handle h, float* m) const {
  float t[16];
  Status s = get_matrix(h, t);
  if (s)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[r * 4 + c] = t[c * 4 + r];
  return s;
}
Status Effect::get_float_array(Handle p, float* v, size_t count) const {
  Status s = array_param(p, count, "GetFloatArray");
  if (!s) return s;
  auto d = load(p);
  for (size_t i = 0; i < count && i < d.size(); ++i) v[i] = float(d[i]);
  return s;
}
Status Effect::get_value(Handle h, void* data, size_t bytes) const {
  Status s = check_param(h, true);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  if (bytes < p.words() * 4)
    return Status::fail("GetValue: '" + p.name + "' holds " + std::to_string(p.words() * 4) +
                        " bytes, the buffer " + std::to_string(bytes));
  std::memcpy(data, &impl_->values[p.offset], p.words() * 4);
  return s;
}
Status Effect::get_string(Handle h, std::string& str) const {
  Status s = check_param(h, false);
  if (!s) return s;
  const Impl::Param& p = impl_->params[size_t(h)];
  if (p.type.base != fx::BaseType::String)
    return Status::fail("GetString: '" + p.name + "' is not a string");
  str = p.string_value;
  return s;
}
Texture* Effect::get_texture(Handle h) const {
  if (!check_param(h, false)) return nullptr;
  return impl_->params[size_t(h)].texture;
}

std::optional<double> Effect::current_value(const std::string& name) const {
  for (Handle h : top_level_) {
    const Impl::Param& p = impl_->params[size_t(h)];
    if (p.name == name && p.numeric() && p.type.base != fx::BaseType::Struct) return load(h).at(0);
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Programs

namespace {

std::string compile_and_link(const Gl& g, const std::string& vs, const std::string& ps,
                             GLuint& program) {
  auto compile = [&](GLenum stage, const std::string& src, GLuint& out) -> std::string {
    out = g.CreateShader(stage);
    const char* text = src.c_str();
    g.ShaderSource(out, 1, &text, nullptr);
    g.CompileShader(out);
    GLint ok = 0;
    g.GetShaderiv(out, GL_COMPILE_STATUS, &ok);
    if (ok) return "";
    char log[4096] = {};
    g.GetShaderInfoLog(out, sizeof log, nullptr, log);
    return std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
  };
  GLuint v = 0, f = 0;
  std::string err = compile(GL_VERTEX_SHADER, vs, v);
  if (err.empty()) err = compile(GL_FRAGMENT_SHADER, ps, f);
  if (err.empty()) {
    program = g.CreateProgram();
    g.AttachShader(program, v);
    g.AttachShader(program, f);
    g.LinkProgram(program);
    GLint ok = 0;
    g.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[4096] = {};
      g.GetProgramInfoLog(program, sizeof log, nullptr, log);
      err = std::string("link: ") + log;
      g.DeleteProgram(program);
      program = 0;
    }
  }
  if (v) g.DeleteShader(v);
  if (f) g.DeleteShader(f);
  return err;
}

}  // namespace

Status Effect::link_pass(size_t index) {
  Impl::GlPass& gp = impl_->passes.at(index);
  const fx::PassProgram* source = nullptr;
  const std::string where = "technique '" + compiled_->techniques[gp.technique].name + "', pass " +
                            std::to_string(gp.pass);
  if (gp.shader_depends_on_parameters) {
    // VertexShader = (vs[NumBones - 1]): the element follows the parameters' current values.
    fx::TranslateOptions opts;
    opts.parameter_value = [this](const std::string& n) { return current_value(n); };
    fx::Diagnostics diags;
    auto prog = fx::translate_pass(*compiled_->effect, gp.technique, gp.pass, opts, diags);
    if (!prog) return Status::fail(where + ": " + diags.format(&compiled_->sources, false));
    gp.translations.push_back(std::make_unique<fx::PassProgram>(std::move(*prog)));
    source = gp.translations.back().get();
  } else {
    const auto& slot = compiled_->techniques[gp.technique].passes[gp.pass];
    if (!slot) return Status::fail(where + " was not translated");
    source = &*slot;
  }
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
  fill_block(prog.source->vertex.reflection, prog.vs_block);
  fill_block(prog.source->pixel.reflection, prog.ps_block);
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
  return Status::success();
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
    if (info->cls != fx::StateClass::Render && info->cls != fx::StateClass::Sampler) continue;
    uint32_t value = 0;
    if (info->kind == fx::ValueKind::Color &&
        (s.value->kind == fx::Expr::Kind::Call || s.value->kind == fx::Expr::Kind::InitList)) {
      // float4(r, g, b, a) -> D3DCOLOR
      uint32_t c = 0;
      const int shift[4] = {16, 8, 0, 24};
      for (size_t i = 0; i < 4 && i < s.value->children.size(); ++i) {
        auto v = fx::eval_number(fx, *s.value->children[i], nullptr, &lookup);
        c |= uint32_t(std::lround(std::clamp(v.value_or(0.0), 0.0, 1.0) * 255.0)) << shift[i];
      }
      value = c;
    } else {
      auto v = fx::eval_number(fx, *s.value, info, &lookup);
      if (!v)
        return Status::fail("pass '" + pass.name + "': the value of state '" + s.name +
                            "' cannot be evaluated");
      value = info->kind == fx::ValueKind::Float ? float_bits(float(*v)) : uint32_t(int64_t(*v));
    }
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
    const Impl::Param& p = impl_->params[size_t(h)];
    if (!p.numeric() || p.type.base == fx::BaseType::Struct)
      return Status::fail("state '" + s.name + "': '" + p.name + "' is not a number, vector or matrix");
    std::vector<double> v = load(h);
    uint32_t R = p.type.rows, C = p.type.cols, per = std::max(1u, R * C);
    bool row_major = p.var && std::count(p.var->modifiers.begin(), p.var->modifiers.end(),
                                         std::string("row_major"));
    for (size_t base = 0; base + per <= v.size(); base += per) {
      if (R > 1 && !row_major) {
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

void Effect::fill_block(const fx::StageReflection& r, std::vector<uint8_t>& block) const {
  block.assign(r.has_globals ? r.globals.size : 0, 0);
  if (!r.has_globals) return;
  std::function<void(const fx::UniformField&, Handle, uint32_t)> write =
      [&](const fx::UniformField& f, Handle h, uint32_t base) {
        const Impl::Param& p = impl_->params[size_t(h)];
        uint32_t count = f.array_size ? f.array_size : 1;
        for (uint32_t e = 0; e < count; ++e) {
          Handle eh = p.elements ? (e < p.children.size() ? p.children[e] : kNoHandle) : h;
          if (eh == kNoHandle) break;
          const Impl::Param& q = impl_->params[size_t(eh)];
          uint32_t at = base + f.offset + e * f.array_stride;
          if (f.scalar == fx::ScalarKind::Struct) {
            for (const fx::UniformField& m : f.members)
              for (Handle c : q.children)
                if (impl_->params[size_t(c)].name == m.name) write(m, c, at);
            continue;
          }
          auto word = [&](uint32_t i) { return impl_->values[q.offset + i]; };
          auto put = [&](uint32_t byte, uint32_t w) {
            if (byte + 4 <= block.size()) std::memcpy(&block[byte], &w, 4);
          };
          if (f.is_matrix) {
            uint32_t R = q.type.rows, C = q.type.cols;
            // HLSL column_major (GL row_major in the block): register j holds column j.
            for (uint32_t r2 = 0; r2 < R; ++r2)
              for (uint32_t c = 0; c < C; ++c) {
                uint32_t w = word(r2 * C + c);
                if (f.row_major)
                  put(at + c * f.matrix_stride + r2 * 4, w);
                else
                  put(at + r2 * f.matrix_stride + c * 4, w);
              }
          } else {
            for (uint32_t c = 0; c < q.elem_size && c < 4; ++c) put(at + c * 4, word(c));
          }
        }
      };
  for (const fx::UniformField& f : r.globals.fields) {
    if (f.internal) continue;
    for (Handle h : top_level_)
      if (impl_->params[size_t(h)].name == f.name) write(f, h, 0);
  }
}

void Effect::overlay_device_constants(const fx::StageReflection& r, std::vector<uint8_t>& block,
                                      ShaderStage stage) const {
  const ShaderConstants& dc = renderer_.constants(stage);
  auto put = [&](uint32_t byte, uint32_t w) {
    if (byte + 4 <= block.size()) std::memcpy(&block[byte], &w, 4);
  };
  for (const fx::UniformField& f : r.globals.fields) {
    if (f.internal || f.scalar == fx::ScalarKind::Struct) continue;
    Handle h = kNoHandle;
    for (Handle t : top_level_)
      if (impl_->params[size_t(t)].name == f.name) h = t;
    if (h == kNoHandle || !impl_->params[size_t(h)].var) continue;
    const Impl::Param& p = impl_->params[size_t(h)];
    auto reg = parse_register(p.var->register_binding, stage);
    if (!reg || reg->first == 's' || reg->first == 't') continue;
    bool is_int = f.scalar != fx::ScalarKind::Float;
    // A register's value as the field's scalar type.
    auto word = [&](uint32_t index, uint32_t component) -> std::optional<uint32_t> {
      if (reg->first == 'c') {
        if (index >= dc.f.size() || dc.f_stamp[index] <= impl_->commit_stamp) return std::nullopt;
        float v = dc.f[index][component];
        return is_int ? uint32_t(int32_t(v)) : float_bits(v);
      }
      if (reg->first == 'i') {
        if (index >= dc.i.size() || dc.i_stamp[index] <= impl_->commit_stamp) return std::nullopt;
        int32_t v = dc.i[index][component];
        return is_int ? uint32_t(v) : float_bits(float(v));
      }
      if (reg->first == 'b') {
        if (index >= dc.b.size() || dc.b_stamp[index] <= impl_->commit_stamp) return std::nullopt;
        return is_int ? uint32_t(dc.b[index]) : float_bits(dc.b[index] ? 1.0f : 0.0f);
      }
      return std::nullopt;
    };
    uint32_t R = p.type.rows, C = p.type.cols;
    // D3D9 registers: HLSL column_major (the default) holds column j in register j, row_major
    // row j. The block's f.row_major is GL's flag, the opposite of HLSL's.
    bool hlsl_row_major = !f.row_major;
    uint32_t per_element = !f.is_matrix ? 1 : hlsl_row_major ? R : C;
    uint32_t count = f.array_size ? f.array_size : 1;
    for (uint32_t e = 0; e < count; ++e) {
      uint32_t base = reg->second + e * per_element, at = f.offset + e * f.array_stride;
      if (!f.is_matrix) {
        for (uint32_t c = 0; c < R * C && c < 4; ++c)
          if (auto w = word(base, c)) put(at + c * 4, *w);
        continue;
      }
      for (uint32_t r2 = 0; r2 < R; ++r2)
        for (uint32_t c = 0; c < C; ++c) {
          auto w = hlsl_row_major ? word(base + r2, c) : word(base + c, r2);
          if (!w) continue;
          put(f.row_major ? at + c * f.matrix_stride + r2 * 4 : at + r2 * f.matrix_stride + c * 4,
              *w);
        }
    }
  }
}

void Effect::bind_samplers() {
  const Gl& g = renderer_.gl();
  const fx::Effect& fx = *compiled_->effect;
  const Impl::Program& prog =
      *impl_
           ->passes[impl_->technique_first_pass[size_t(current_technique_ - kTechniqueBase)] +
                    size_t(current_pass_)]
           .current;
  fx::ValueLookup lookup = [this](const std::string& n) { return current_value(n); };
  for (const fx::StageReflection* r :
       {&prog.source->vertex.reflection, &prog.source->pixel.reflection}) {
    for (const fx::SamplerBinding& b : r->samplers) {
      const fx::Variable* var = fx.find_variable(b.name);
      auto so = impl_->samplers.find(b.name);
      if (!var || so == impl_->samplers.end()) continue;
      SamplerValues sv;
      Texture* tex = nullptr;
      auto apply = [&](uint32_t id, uint32_t value) {
        if (id < SAMP_COUNT) sv.v[id] = value;
        if (id == fx::kD3D10FilterState) {
          D3D9Filters f = DecodeD3D10Filter(value);
          sv.v[SAMP_MINFILTER] = f.min;
          sv.v[SAMP_MAGFILTER] = f.mag;
          sv.v[SAMP_MIPFILTER] = f.mip;
        }
      };
      if (var->initializer && var->initializer->kind == fx::Expr::Kind::SamplerState) {
        for (const fx::StateAssignment& s : var->initializer->states) {
          const fx::StateInfo* info = fx::find_sampler_state(s.name);
          if (!info) continue;
          if (info->cls == fx::StateClass::Texture) continue;  // sampler_texture below
          if (info->kind == fx::ValueKind::Color && (s.value->kind == fx::Expr::Kind::Call ||
                                                     s.value->kind == fx::Expr::Kind::InitList)) {
            for (size_t i = 0; i < 4 && i < s.value->children.size(); ++i)
              sv.border[i] =
                  float(fx::eval_number(fx, *s.value->children[i], nullptr, &lookup).value_or(0));
            sv.v[SAMP_BORDERCOLOR] = 0xfffffffeu;  // marks "border from floats"
            continue;
          }
          auto v = fx::eval_number(fx, *s.value, info, &lookup);
          if (!v) continue;
          apply(info->d3d_id,
                info->kind == fx::ValueKind::Float ? float_bits(float(*v)) : uint32_t(int64_t(*v)));
        }
      }
      // <tex> or an element of a texture array, <textures[1]> ("textures[1]" by name).
      if (const fx::Expr* t = fx::sampler_texture(*var)) {
        Handle th = parameter_by_name(kNoHandle, fx::expr_to_hlsl(*t));
        if (th != kNoHandle) tex = impl_->params[size_t(th)].texture;
      }
      if (!tex) {
        // No texture of its own (sampler s : register(s0)): the device's SetTexture(stage).
        auto reg = parse_register(var->register_binding, ShaderStage::Pixel);
        tex = renderer_.texture(reg && reg->first == 's' ? reg->second : b.unit);
      }
      if (b.unit < impl_->pass_sampler_overrides.size())
        for (const auto& [id, value] : impl_->pass_sampler_overrides[b.unit]) apply(id, value);
      GLuint s = so->second;
      auto applied = impl_->sampler_applied.find(s);
      bool same = applied != impl_->sampler_applied.end() && applied->second == sv;
      impl_->sampler_applied[s] = sv;
      if (!same) {
        g.SamplerParameteri(s, GL_TEXTURE_WRAP_S, GLint(DecodeAddress(sv.v[SAMP_ADDRESSU])));
        g.SamplerParameteri(s, GL_TEXTURE_WRAP_T, GLint(DecodeAddress(sv.v[SAMP_ADDRESSV])));
        g.SamplerParameteri(s, GL_TEXTURE_WRAP_R, GLint(DecodeAddress(sv.v[SAMP_ADDRESSW])));
        std::array<float, 4> border =
            sv.v[SAMP_BORDERCOLOR] == 0xfffffffeu ? sv.border : DecodeColor(sv.v[SAMP_BORDERCOLOR]);
        g.SamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, border.data());
        g.SamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GLint(DecodeMagFilter(sv.v[SAMP_MAGFILTER])));
        g.SamplerParameteri(s, GL_TEXTURE_MIN_FILTER,
                            GLint(DecodeMinFilter(sv.v[SAMP_MINFILTER], sv.v[SAMP_MIPFILTER])));
        g.SamplerParameterf(s, GL_TEXTURE_LOD_BIAS, bits_float(sv.v[SAMP_MIPMAPLODBIAS]));
        // MaxMipLevel is the largest (most detailed) level used: a minimum LOD.
        g.SamplerParameterf(s, GL_TEXTURE_MIN_LOD, float(sv.v[SAMP_MAXMIPLEVEL]));
        bool aniso = sv.v[SAMP_MINFILTER] == 3;
        g.SamplerParameterf(s, kTextureMaxAnisotropy,
                            aniso ? float(std::max(1u, sv.v[SAMP_MAXANISOTROPY])) : 1.0f);
        g.SamplerParameteri(s, kTextureSrgbDecode,
                            GLint(sv.v[SAMP_SRGBTEXTURE] ? kDecode : kSkipDecode));
      }
      g.ActiveTexture(GL_TEXTURE0 + b.unit);
      GLenum target = b.glsl_type == "samplerCube" ? GL_TEXTURE_CUBE_MAP
                      : b.glsl_type == "sampler3D" ? GL_TEXTURE_3D
                                                   : GL_TEXTURE_2D;
      g.BindTexture(target, tex ? tex->id() : 0);
      g.BindSampler(b.unit, s);
    }
  }
  g.ActiveTexture(GL_TEXTURE0);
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
  return gp.current && gp.current->source->generated_vertex;
}

Status Effect::draw(bool clip_space) {
  if (!in_pass_) return Status::fail("draw: invalid call outside BeginPass/EndPass");
  const Viewport& vp = renderer_.viewport();
  float W = float(std::max(1u, vp.width)), H = float(std::max(1u, vp.height));
  bool pretransformed = pass_has_generated_vertex_stage();
  Vertex v[4];
  const float uv[4][2] = {
      {0, 0}, {1, 0}, {0, 1}, {1, 1}};  // a clockwise strip, as D3D9 front faces
  for (int i = 0; i < 4; ++i) {
    float u = uv[i][0], t = uv[i][1];
    if (pretransformed) {
      // XYZRHW: D3D9 apps place the quad's corners at -0.5 and W - 0.5 for texel-exact mapping.
      v[i] = {clip_space ? u * W : u * W - 0.5f, clip_space ? t * H : t * H - 0.5f, 0, 1, u, t};
    } else if (clip_space) {
      v[i] = {u * 2 - 1, 1 - t * 2, 0, 1, u, t};
    } else {
      // The same corners in clip space: half a pixel up and left of -1..1.
      v[i] = {u * 2 - 1 - 1 / W, 1 - t * 2 + 1 / H, 0, 1, u, t};
    }
  }
  return draw_vertices(v, 4, true);
}

Status Effect::draw_vertices(const Vertex* vertices, size_t count, bool strip) {
  if (!in_pass_) return Status::fail("draw: invalid call outside BeginPass/EndPass");
  const Gl& g = renderer_.gl();
  Impl::GlPass& gp =
      impl_->passes[impl_->technique_first_pass[size_t(current_technique_ - kTechniqueBase)] +
                    size_t(current_pass_)];
  Impl::Program& prog = *gp.current;
  const Viewport& vp = renderer_.viewport();
  float W = float(std::max(1u, vp.width)), H = float(std::max(1u, vp.height));
  renderer_.apply_states();
  g.UseProgram(prog.program);
  // fx9's own uniforms: the render-target size and the alpha test.
  auto patch = [&](const fx::StageReflection& r, std::vector<uint8_t>& block, const char* name,
                   std::array<float, 4> v) {
    for (const fx::UniformField& f : r.globals.fields)
      if (f.internal && f.name == name && f.offset + 16 <= block.size())
        std::memcpy(&block[f.offset], v.data(), 16);
  };
  patch(prog.source->vertex.reflection, prog.vs_block, "fx9_RenderTargetSize",
        {W, H, 1.0f / W, 1.0f / H});
  // D3D10 texture objects' GetDimensions and Load read the bound texture's size.
  for (int stage = 0; stage < 2; ++stage) {
    const fx::StageReflection& r =
        stage == 0 ? prog.source->vertex.reflection : prog.source->pixel.reflection;
    std::vector<uint8_t>& block = stage == 0 ? prog.vs_block : prog.ps_block;
    for (const fx::UniformField& f : r.globals.fields) {
      if (!f.internal || f.name.rfind(fx::kTextureSizePrefix, 0) != 0) continue;
      Handle h = parameter_by_name(kNoHandle, f.name.substr(std::strlen(fx::kTextureSizePrefix)));
      const Texture* t = h == kNoHandle ? nullptr : impl_->params[size_t(h)].texture;
      std::array<float, 4> size = {0, 0, 0, 0};
      if (t) size = {float(t->width()), float(t->height()), float(t->depth()), float(t->levels())};
      patch(r, block, f.name.c_str(), size);
    }
  }
  const RenderStates& rs = renderer_.states();
  patch(prog.source->pixel.reflection, prog.ps_block, "fx9_AlphaTest",
        {rs.get(15) ? float(rs.get(25)) : 0.0f, float(rs.get(24) & 0xff) / 255.0f, 0, 0});
  overlay_device_constants(prog.source->vertex.reflection, prog.vs_block, ShaderStage::Vertex);
  overlay_device_constants(prog.source->pixel.reflection, prog.ps_block, ShaderStage::Pixel);
  for (int stage = 0; stage < 2; ++stage) {
    const auto& block = stage == 0 ? prog.vs_block : prog.ps_block;
    if (block.empty()) continue;
    g.BindBuffer(GL_UNIFORM_BUFFER, impl_->ubo[stage]);
    g.BufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.size()), block.data(), GL_STREAM_DRAW);
    g.BindBufferBase(GL_UNIFORM_BUFFER, GLuint(stage), impl_->ubo[stage]);
  }
  bind_samplers();
  g.BindVertexArray(renderer_.quad_vao());
  g.BindBuffer(GL_ARRAY_BUFFER, renderer_.quad_vbo());
  g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(count * sizeof(Vertex)), vertices, GL_STREAM_DRAW);
  for (const fx::StageInput& in : prog.source->vertex.reflection.inputs) {
    GLuint loc = in.location;
    if (in.semantic == "POSITION0" || in.semantic == "TEXCOORD0") {
      g.EnableVertexAttribArray(loc);
      bool pos = in.semantic == "POSITION0";
      g.VertexAttribPointer(loc, pos ? 4 : 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                            reinterpret_cast<const void*>(pos ? 0 : 4 * sizeof(float)));
    } else if (in.semantic == "COLOR0" && prog.source->generated_vertex) {
      // A pre-transformed quad without a diffuse colour is opaque white in D3D9 (the FVF
      // default), as SpriteBatch-style pixel shaders multiplying by COLOR0 expect.
      g.DisableVertexAttribArray(loc);
      g.VertexAttrib4f(loc, 1, 1, 1, 1);
    } else {
      // Streams the quad does not carry read D3D9's default (0, 0, 0, 1).
      g.DisableVertexAttribArray(loc);
      g.VertexAttrib4f(loc, 0, 0, 0, 1);
    }
  }
  g.DrawArrays(strip ? GL_TRIANGLE_STRIP : GL_TRIANGLES, 0, GLsizei(count));
  for (const fx::StageInput& in : prog.source->vertex.reflection.inputs)
    g.DisableVertexAttribArray(in.location);
  g.BindVertexArray(0);
  std::string err = take_gl_errors(g);
  if (!err.empty())
    return Status::fail("draw in technique '" + compiled_->techniques[gp.technique].name +
                        "', pass " + std::to_string(gp.pass) + ": " + err);
  return Status::success();
}

}  // namespace rt
