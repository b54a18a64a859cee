#include "runtime/shader.h"

#include "draw_call.h"
#include "parameter_store.h"
#include "sampler_binding.h"

namespace rt {

namespace {

// One stage's constant table. Its writes are stamped on the renderer's clock, so a later
// SetShaderConstantF on the same register wins and an earlier one loses, as both write the
// same D3D9 registers.
class StageConstants : public Parameters {
 public:
  explicit StageConstants(Renderer& r) : renderer_(r) {}
  void build(const fx::Effect& fx) {
    build_parameters(fx);
    stamp = renderer_.next_stamp();
  }
  const ParameterStore& data() const { return store(); }
  uint64_t stamp = 0;

 private:
  void values_changed() override { stamp = renderer_.next_stamp(); }
  Renderer& renderer_;
};

struct StageState {
  std::unique_ptr<fx::CompiledEffect> compiled;
  const fx::StageProgram* program = nullptr;
  std::unique_ptr<StageConstants> constants;
  std::unique_ptr<SamplerBinder> samplers;
  std::vector<uint8_t> block;
};

}  // namespace

struct Shader::Impl {
  StageState stages[2];  // vertex, pixel
  bool generated_vertex = false;
  GLuint program = 0;
  GLuint ubo[2] = {0, 0};
};

Shader::Shader(Renderer& renderer) : renderer_(renderer), impl_(std::make_unique<Impl>()) {}

Shader::~Shader() {
  const Gl& g = renderer_.gl();
  if (impl_->program) g.DeleteProgram(impl_->program);
  g.DeleteBuffers(2, impl_->ubo);
}

std::unique_ptr<Shader> Shader::create(Renderer& renderer, const Source& vertex,
                                       const Source& pixel, const fx::CompileOptions& options,
                                       std::string& errors) {
  errors.clear();
  if (vertex.path.empty() && pixel.path.empty()) {
    errors = "fx9: error: a shader needs a vertex or a pixel shader file\n";
    return nullptr;
  }
  auto sh = std::unique_ptr<Shader>(new Shader(renderer));
  const Source* sources[2] = {&vertex, &pixel};
  for (int i = 0; i < 2; ++i) {
    if (sources[i]->path.empty()) continue;
    fx::CompileOptions o = options;
    o.technique.reset();
    o.pass.reset();
    o.standalone = fx::CompileOptions::StandAlone{sources[i]->profile, sources[i]->entry};
    auto compiled = fx::compile_effect_file(sources[i]->path, o);
    errors += compiled->format_diagnostics();
    if (!compiled->ok()) return nullptr;
    sh->impl_->stages[i].compiled = std::move(compiled);
  }
  // A missing stage is the generated one of the other file's compile.
  for (int i = 0; i < 2; ++i) {
    StageState& st = sh->impl_->stages[i];
    const fx::CompiledEffect& from =
        st.compiled ? *st.compiled : *sh->impl_->stages[1 - i].compiled;
    const fx::PassProgram& pass = *from.techniques.at(0).passes.at(0);
    st.program = i == 0 ? &pass.vertex : &pass.pixel;
    if (i == 0) sh->impl_->generated_vertex = pass.generated_vertex;
    const fx::Effect& fx = *from.effect;
    st.constants = std::make_unique<StageConstants>(renderer);
    st.constants->build(fx);
    st.samplers = std::make_unique<SamplerBinder>(renderer.gl());
    st.samplers->create(fx);
  }
  const Gl& g = renderer.gl();
  std::string err = compile_and_link(g, sh->impl_->stages[0].program->glsl,
                                     sh->impl_->stages[1].program->glsl, sh->impl_->program);
  if (!err.empty()) {
    errors += "fx9: error: the GL driver rejected the shader pair: " + err + "\n";
    return nullptr;
  }
  g.GenBuffers(2, sh->impl_->ubo);
  return sh;
}

Parameters& Shader::constants(ShaderStage stage) {
  return *impl_->stages[stage == ShaderStage::Vertex ? 0 : 1].constants;
}

const fx::CompiledEffect& Shader::compiled(ShaderStage stage) const {
  const StageState& st = impl_->stages[stage == ShaderStage::Vertex ? 0 : 1];
  return st.compiled ? *st.compiled : *impl_->stages[stage == ShaderStage::Vertex ? 1 : 0].compiled;
}

Status Shader::draw_quad() {
  return draw(false);
}
Status Shader::draw_clip_quad() {
  return draw(true);
}

Status Shader::draw(bool clip_space) {
  auto v = quad_vertices(renderer_.viewport(), impl_->generated_vertex, clip_space);
  return draw_vertices(v.data(), v.size(), true);
}

Status Shader::draw_vertices(const QuadVertex* vertices, size_t count, bool strip) {
  // Outside an effect in an application's context: fx9's state for this draw, then theirs back.
  auto kept = renderer_.keep_application_state();
  if (kept) renderer_.reclaim_gl();
  StageBinding binding[2];
  for (int i = 0; i < 2; ++i) {
    StageState& st = impl_->stages[i];
    st.constants->data().fill_block(st.program->reflection, st.block);
    const fx::CompiledEffect& from = compiled(i == 0 ? ShaderStage::Vertex : ShaderStage::Pixel);
    binding[i] = {st.program, from.effect.get(), &st.constants->data(), st.samplers.get(),
                  nullptr,    &st.block,         st.constants->stamp};
  }
  std::string err = draw_with(renderer_, impl_->program, impl_->ubo, binding[0], binding[1],
                              impl_->generated_vertex, vertices, count, strip);
  if (!err.empty()) return Status::fail("Shader draw: " + err);
  return Status::success();
}

}  // namespace rt
