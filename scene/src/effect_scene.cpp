#include "scene/effect_scene.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "fx/ast.h"
#include "fx/effect_compiler.h"
#include "fx/token.h"
#include "runtime/texture_file.h"
#include "scene/mesh.h"
#include "scene/resources.h"
#include "scene/script.h"
#include "scene/shader_hosts.h"

namespace scene {

namespace {

// D3DCOLOR of the background a material is drawn over: FX Composer's dark grey.
constexpr uint32_t kBackground = 0xff333338;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

rt::TextureType sampler_texture_type(const fx::Variable& sampler) {
  std::string t = lower(sampler.type.name);
  if (t.find("cube") != std::string::npos) return rt::TextureType::Cube;
  if (t.find("3d") != std::string::npos || t.find("volume") != std::string::npos)
    return rt::TextureType::Tex3D;
  return rt::TextureType::Tex2D;
}

}  // namespace

// What ScriptExternal=color draws: the scene a post-processing effect works on, which fx9 has
// as a picture (the default image) stretched over the current render target.
constexpr const char* kExternalScene = R"(
texture Scene;
sampler SceneSampler = sampler_state {
  Texture = <Scene>; MinFilter = Linear; MagFilter = Linear; AddressU = Clamp; AddressV = Clamp;
};
float4 copy(float2 uv : TEXCOORD0) : COLOR { return tex2D(SceneSampler, uv); }
technique Copy { pass p { ZEnable = false; AlphaBlendEnable = false; CullMode = None;
                          PixelShader = compile ps_2_0 copy(); } }
)";

struct EffectScene::Impl {
  rt::Renderer& renderer;
  std::string path;
  SceneOptions options;
  std::unique_ptr<rt::Effect> effect;
  rt::Handle technique = rt::kNoHandle;
  std::vector<std::unique_ptr<rt::Texture>> textures;
  std::vector<Binding> bindings;  // textures and hosts; the SAS report is added in front
  std::vector<std::string> files;
  hostmath::Vector3 center{0, 0, 0};
  float radius = 1.0f;
  const ShaderHost* host = nullptr;
  uint32_t frames_drawn = 0;
  std::unique_ptr<GpuMesh> mesh;  // made on load when a pass draws geometry
  SceneBindings sas;
  std::vector<Binding> report;           // sas's report, then the textures' and the host's lines
  std::unique_ptr<ScriptRunner> script;  // the effect's DXSAS script, when it has one
  Resources resources;  // textures the effect's annotations name (files, fills, placeholders)
  std::unique_ptr<rt::Effect> external;  // draws the scene picture for ScriptExternal=color
  std::unique_ptr<rt::Texture> external_picture;

  explicit Impl(rt::Renderer& r) : renderer(r) {}

  // --tex NAME=FILE: NAME is a texture parameter, a sampler (its texture, or its device stage)
  // or s0..s15.
  std::string bind_named_texture(const std::string& name, const std::string& file) {
    const fx::Effect& ast = *effect->compiled().effect;
    rt::TextureData data;
    if (std::string e = rt::read_texture_file(file, data); !e.empty()) return e;
    std::string error;
    auto texture = rt::create_texture(renderer.device(), data, error);
    if (!texture) return name + ": " + error;
    std::string target = name;
    std::optional<uint32_t> stage;
    if (name.size() >= 2 && (name[0] == 's' || name[0] == 'S') &&
        name.find_first_not_of("0123456789", 1) == std::string::npos && !ast.find_variable(name))
      stage = fx::parse_bounded_uint(name.substr(1), 15);
    else if (const fx::Variable* v = ast.find_variable(name);
             v && v->type.base == fx::BaseType::Sampler) {
      if (const fx::Expr* t = fx::sampler_texture(*v))
        target = fx::expr_to_hlsl(*t);
      else
        stage = sampler_stage(*effect, *v);
    }
    if (stage) {
      if (std::string e = renderer.set_texture(*stage, texture.get()); !e.empty())
        return "--tex " + name + ": " + e;
    } else {
      rt::Handle h = effect->parameter_by_name(rt::kNoHandle, target);
      if (h == rt::kNoHandle)
        return "no texture parameter, sampler or sampler stage (s0..s15) named '" + name +
               "' (from --tex)";
      if (rt::Status s = effect->set_texture(h, texture.get()); !s)
        return "--tex " + name + ": " + s.message;
    }
    bindings.push_back(
        {rt::kNoHandle, name, "texture", file + " (--tex)", BindingKind::Annotation});
    textures.push_back(std::move(texture));
    return "";
  }

  std::string apply_set(const std::string& name, const std::string& value) {
    rt::Handle h = effect->parameter_by_name(rt::kNoHandle, name);
    // c0..c255 with no parameter of that name: the device's constant registers, as a host
    // would set them (SetPixelShaderConstantF and SetVertexShaderConstantF).
    if (h == rt::kNoHandle && name.size() >= 2 && (name[0] == 'c' || name[0] == 'C'))
      if (auto reg =
              fx::parse_bounded_uint(name.substr(1), rt::ShaderConstants::kFloatRegisters - 1)) {
        std::vector<float> nums;
        if (!parse_set_value(value, nums) || nums.size() > 4)
          return "--set " + name + ": '" + value + "' is not 1 to 4 comma-separated numbers";
        nums.resize(4, 0.0f);
        for (rt::ShaderStage stage : {rt::ShaderStage::Pixel, rt::ShaderStage::Vertex})
          if (std::string e = renderer.set_shader_constant_f(stage, *reg, nums.data(), 1);
              !e.empty())
            return "--set " + name + ": " + e;
        bindings.push_back(
            {rt::kNoHandle, name, "register", value + " (--set)", BindingKind::Annotation});
        return "";
      }
    if (h == rt::kNoHandle) return "no parameter named '" + name + "' (from --set)";
    auto desc = effect->describe(h);
    rt::Status s;
    if (desc->type == "string") {
      s = effect->set_string(h, value);
    } else {
      std::vector<float> nums;
      if (!parse_set_value(value, nums))
        return "--set " + name + ": '" + value + "' is not a number or a comma-separated list";
      s = effect->set_float_array(h, nums.data(), nums.size());
    }
    return s ? "" : "--set " + name + ": " + s.message;
  }

  // Every texture a pass of the technique samples that still has none: the default image for a
  // 2D texture (the picture a post-processing effect works on), else a placeholder; a warning
  // in `diagnostics` names each.
  std::string fill_unbound_textures(std::string& diagnostics) {
    const fx::Effect& ast = *effect->compiled().effect;
    std::set<std::string> done;
    for (const auto& t : effect->compiled().techniques)
      for (const auto& pass : t.passes) {
        if (!pass) continue;
        for (const fx::StageReflection* r : {&pass->vertex.reflection, &pass->pixel.reflection})
          for (const fx::SamplerBinding& b : r->samplers) {
            const fx::Variable* sampler = ast.find_variable(b.name);
            if (!sampler) continue;
            // Each element of a sampler array initialised with sampler_states names its own.
            for (uint32_t element = 0; element < fx::sampler_state_count(*sampler); ++element) {
              if (!done.insert(b.name + "[" + std::to_string(element) + "]").second) continue;
              const fx::Expr* t_expr = fx::sampler_texture(*sampler, element);
              // The texture's own declaration (textureCUBE, texture3D) says more than a generic
              // `sampler` does.
              rt::TextureType type = sampler_texture_type(*sampler);
              if (const fx::Variable* tv =
                      t_expr ? ast.find_variable(fx::expr_to_hlsl(*t_expr)) : nullptr;
                  tv && type == rt::TextureType::Tex2D)
                type = sampler_texture_type(*tv);
              rt::Handle h = rt::kNoHandle;
              std::optional<uint32_t> stage;
              std::string what;
              if (t_expr) {
                what = fx::expr_to_hlsl(*t_expr);
                h = effect->parameter_by_name(rt::kNoHandle, what);
                if (h == rt::kNoHandle || effect->get_texture(h)) continue;
                // A script's render targets are made and bound by the script runner.
                if (const fx::Variable* tv = ast.find_variable(what);
                    tv && lower(tv->semantic).find("rendercolortarget") != std::string::npos)
                  continue;
              } else {
                stage = sampler_stage(*effect, *sampler);
                if (!stage || renderer.texture(*stage)) continue;
                what = "s" + std::to_string(*stage);
                // A pass that binds the stage itself (Texture[n] = <t>, Sampler[n] = (s): assembly
                // and bytecode shaders) reads that texture parameter: fill it instead.
                for (const fx::Technique& tech : ast.techniques)
                  for (const fx::Pass& tp : tech.passes)
                    if (const fx::Expr* bound = fx::pass_stage_texture(ast, tp, *stage);
                        bound && h == rt::kNoHandle) {
                      rt::Handle ph =
                          effect->parameter_by_name(rt::kNoHandle, fx::expr_to_hlsl(*bound));
                      if (ph != rt::kNoHandle) {
                        h = ph;
                        what = fx::expr_to_hlsl(*bound);
                      }
                    }
                if (h != rt::kNoHandle && effect->get_texture(h)) continue;
              }
              rt::TextureData data;
              std::string source;
              if (type == rt::TextureType::Tex2D && !options.default_image.empty() &&
                  rt::read_texture_file(options.default_image, data).empty()) {
                source = options.default_image + " (the default image: no file named)";
              } else {
                bool normal = lower(what).find("norm") != std::string::npos ||
                              lower(what).find("bump") != std::string::npos;
                data = rt::placeholder_texture(
                    normal ? rt::Placeholder::FlatNormal : rt::Placeholder::Checker, type);
                source = normal ? "placeholder: flat normal map (no file named)"
                                : "placeholder: checker (no file named)";
              }
              std::string error;
              auto texture = rt::create_texture(renderer.device(), data, error);
              if (!texture) return what + ": " + error;
              if (h == rt::kNoHandle) {  // the device's stage: nothing in the pass binds it
                if (std::string e = renderer.set_texture(stage.value_or(0), texture.get());
                    !e.empty())
                  return e;
              } else if (rt::Status s = effect->set_texture(h, texture.get()); !s) {
                return what + ": " + s.message;
              }
              diagnostics += path + ": warning: texture '" + what + "' (sampled through " + b.name +
                             ") has no file: using the " + source + "\n";
              bindings.push_back({rt::kNoHandle, what, "texture", source, BindingKind::Default});
              textures.push_back(std::move(texture));
            }
          }
      }
    return "";
  }

  // The effect's DXSAS script (a runner only when it has Script annotations).
  std::string load_script(std::string& diagnostics) {
    std::string errors;
    ScriptOptions so;
    so.technique = options.technique;  // "" : the global script's Technique command
    auto runner = ScriptRunner::create(renderer, *effect, so, errors);
    if (!runner) return errors.empty() ? "the effect's script is malformed" : errors;
    if (!errors.empty()) diagnostics += errors;
    if (runner->program().scripted()) script = std::move(runner);
    return "";
  }

  bool draws_geometry() const {
    if (script) return script->program().draws_geometry();
    uint32_t passes = uint32_t(effect->compiled().techniques.at(technique_index()).passes.size());
    for (uint32_t p = 0; p < passes; ++p)
      if (pass_draws_mesh(p)) return true;
    return false;
  }

  // The mesh, when a pass draws geometry: built in or from a file; the camera frames its bounds.
  // Vertex inputs the mesh cannot feed read D3D9's (0, 0, 0, 1), with a warning naming them.
  std::string load_mesh(std::string& diagnostics) {
    if (!draws_geometry()) return "";
    Mesh m;
    if (std::string e = scene::load_mesh(options.mesh, m); !e.empty()) return e;
    Bounds b = m.bounds();
    center = b.centre;
    radius = b.radius > 0 ? b.radius : 1.0f;
    std::string error;
    mesh = upload_mesh(renderer.device(), m, error);
    if (!mesh) return options.mesh + ": " + error;
    std::vector<std::string> unfed =
        effect->unfed_vertex_inputs(technique, mesh->vertices.layout());
    if (!unfed.empty()) {
      std::string list;
      for (const std::string& u : unfed) list += (list.empty() ? "" : ", ") + u;
      diagnostics += path + ": warning: the mesh '" + options.mesh + "' has no " + list +
                     ": the vertex shader reads (0, 0, 0, 1) there\n";
    }
    return "";
  }

  size_t technique_index() const { return size_t(technique - effect->technique(0)); }

  // ScriptExternal=color: the default image (or the checker) over the current render target.
  rt::Status draw_external_scene() {
    if (!external) {
      std::string errors;
      external = rt::Effect::create_from_memory(renderer, "fx9-external-scene.fx", kExternalScene,
                                                {}, errors);
      if (!external) return rt::Status::fail("the external scene: " + errors);
      rt::TextureData data;
      if (options.default_image.empty() ||
          !rt::read_texture_file(options.default_image, data).empty())
        data = rt::placeholder_texture(rt::Placeholder::Checker);
      std::string error;
      external_picture = rt::create_texture(renderer.device(), data, error);
      if (!external_picture) return rt::Status::fail("the external scene: " + error);
      rt::Status st = external->set_texture(external->parameter_by_name(rt::kNoHandle, "Scene"),
                                            external_picture.get());
      if (!st) return st;
    }
    rt::Status st = external->set_technique(external->technique(0));
    uint32_t passes = 0;
    if (st) st = external->begin(&passes);
    if (st) st = external->begin_pass(0);
    if (st) st = external->draw_quad();
    if (st) st = external->end_pass();
    if (st) st = external->end();
    return st;
  }

  // Parameters without an initializer that no semantic, annotation or name bound are zero in
  // D3D9, where the application was expected to set them; zero colours, intensities and bone
  // palettes draw nothing. They get what such a host sets (said in the report; --set wins):
  // matrices identity, a material's colours white, intensities and scales 1, blur weights 1/N.
  void set_host_defaults(const SceneOptions& opts) {
    const fx::Effect& ast = *effect->compiled().effect;
    const bool geometry = draws_geometry();
    auto has = [](const std::string& name, std::initializer_list<const char*> words) {
      std::string n = lower(name);
      for (const char* w : words)
        if (n.find(w) != std::string::npos) return true;
      return false;
    };
    for (Binding& b : report) {
      if (b.kind != BindingKind::Default || b.parameter == rt::kNoHandle) continue;
      const fx::Variable* v = ast.find_variable(b.name);
      if (!v || v->initializer || !v->type.is_numeric()) continue;
      bool set_by_user = false;
      for (const auto& [name, value] : opts.sets) set_by_user |= name == b.name;
      if (set_by_user) continue;
      auto d = effect->describe(b.parameter);
      if (!d) continue;
      uint32_t count = std::max(1u, d->elements), n = d->rows * d->columns;
      std::vector<float> values;
      std::string what;
      auto annotation = [&](const char* name) {
        auto a = effect->annotation(b.parameter, name);
        return a ? lower(a->string) : std::string();
      };
      const std::string semantic = lower(v->semantic);
      const bool matrix =
          d->cls == rt::ParameterClass::MatrixRows || d->cls == rt::ParameterClass::MatrixColumns;
      if (semantic == "controlobject" && !matrix) {
        // MikuMikuEffect: the accessory the effect is loaded on, as MMD places a new one: scale
        // "Si" 1 (MME hands the scale over as Si x 10), transparency "Tr" 1, at the origin.
        std::string item = annotation("item");
        float value = item == "tr" ? 1.0f : (item.empty() || item == "si") ? 10.0f : 0.0f;
        if (n == 1)
          values.assign(count, value);
        else
          for (uint32_t e = 0; e < count; ++e)
            for (uint32_t c = 0; c < n; ++c) values.push_back(c == 3 ? 1.0f : 0.0f);
        what = "MME: a new accessory's " +
               (item.empty() ? std::string(n == 1 ? "scale" : "position") : item);
      } else if (annotation("Object") == "geometry" &&
                 (semantic == "diffuse" || semantic == "ambient" || semantic == "specular")) {
        values.assign(size_t(count) * n, 1.0f);  // MME: the object's material, white
        what = "MME: the object's " + semantic + " material, white";
      } else if (matrix) {
        for (uint32_t e = 0; e < count; ++e)
          for (uint32_t r = 0; r < d->rows; ++r)
            for (uint32_t c = 0; c < d->columns; ++c) values.push_back(r == c ? 1.0f : 0.0f);
        what = count > 1 ? "identity matrices" : "identity";
      } else if (geometry && n >= 3 &&
                 has(b.name, {"color", "colour", "tint", "diffuse", "albedo"})) {
        // Only on materials (an object's colour multiplies; a post effect's often adds).
        values.assign(size_t(count) * n, 1.0f);
        what = "white";
      } else if (has(b.name, {"weight"}) && count > 1) {
        values.assign(size_t(count) * n, 1.0f / float(count));
        what = "1/" + std::to_string(count) + " each";
      } else if (has(b.name, {"intensity", "scale", "strength", "amount", "opacity", "exposure",
                              "saturation", "contrast", "gamma", "power"})) {
        values.assign(size_t(count) * n, 1.0f);
        what = "1";
      } else {
        continue;
      }
      if (!effect->set_float_array(b.parameter, values.data(), values.size())) continue;
      // Still the effect's own parameter for the panel and --set: the kind stays Default.
      b.bound_to = what + " (no initializer: what a host sets; --set overrides)";
    }
  }

  rt::Status draw_pass_contents(uint32_t pass, std::optional<DrawKind> kind) {
    bool geometry = kind ? *kind != DrawKind::Buffer : pass_draws_mesh(pass);
    if (geometry && mesh) return effect->draw_indexed_primitive(mesh->vertices, mesh->indices);
    return effect->draw_quad();
  }

  const fx::PassProgram* pass_program(uint32_t pass) const {
    const auto& passes = effect->compiled().techniques.at(technique_index()).passes;
    return pass < passes.size() && passes[pass] ? &*passes[pass] : nullptr;
  }

  // Whether pass `pass` takes the mesh (its vertex stage transforms object-space vertices: a
  // vertex shader reading a matrix or normals, or fixed-function transform and lighting) or the
  // screen quad (post-processing).
  bool pass_draws_mesh(uint32_t pass) const {
    const fx::PassProgram* p = pass_program(pass);
    if (!p) return false;
    if (p->generated_vertex) return p->fixed_function_transform;
    for (const fx::UniformField& f : p->vertex.reflection.globals.fields)
      if (!f.internal && f.is_matrix) return true;
    for (const fx::StageInput& in : p->vertex.reflection.inputs)
      if (in.semantic.rfind("NORMAL", 0) == 0 || in.semantic.rfind("TANGENT", 0) == 0) return true;
    return false;
  }
};

EffectScene::EffectScene() = default;
EffectScene::~EffectScene() = default;

std::unique_ptr<EffectScene> EffectScene::load(rt::Renderer& renderer, const std::string& path,
                                               const fx::CompileOptions& compile,
                                               const SceneOptions& options,
                                               std::string& diagnostics) {
  std::unique_ptr<EffectScene> scene(new EffectScene());
  scene->impl_ = std::make_unique<Impl>(renderer);
  Impl& s = *scene->impl_;
  s.path = path;
  s.options = options;
  s.effect = rt::Effect::create_from_file(renderer, path, compile, diagnostics);
  if (!s.effect) return nullptr;
  // A file of shaders without techniques (a video player's pixel shader, an fxc /T /E file)
  // draws as fxc would compile it: main() as a ps_3_0 pixel shader over the screen quad.
  if (auto standalone = fx::standalone_main_options(s.effect->compiled(), compile)) {
    std::string again;
    auto shader = rt::Effect::create_from_file(renderer, path, *standalone, again);
    diagnostics += again;
    if (!shader) return nullptr;
    diagnostics += path +
                   ": note: no technique: main() drawn as a ps_3_0 pixel shader over the "
                   "screen quad (--profile and --entry choose otherwise)\n";
    s.effect = std::move(shader);
    // float4 p0 : register(c0) beside sampler s0 : register(s0) is MPC-HC's template: bind its
    // registers as the player does unless --host says otherwise.
    const fx::Effect& ast = *s.effect->compiled().effect;
    const fx::Variable* p0 = ast.find_variable("p0");
    if (options.host.empty() && p0 && lower(p0->register_binding) == "c0")
      s.options.host = "mpc-hc";
  }
  for (size_t i = 0; i < s.effect->compiled().sources.size(); ++i)
    s.files.push_back(s.effect->compiled().sources.file(uint32_t(i)).path);
  auto fail = [&](const std::string& message) -> std::unique_ptr<EffectScene> {
    diagnostics += "fx9: error: " + message + "\n";
    return nullptr;
  };
  if (std::string e = scene->set_technique(options.technique); !e.empty()) return fail(e);
  if (!s.options.host.empty()) {
    s.host = find_shader_host(s.options.host);
    if (!s.host) return fail("unknown shader host '" + s.options.host + "'");
    if (options.host.empty())
      diagnostics += path + ": note: p0 in c0: MPC-HC's registers bound (--host chooses another)\n";
    s.bindings.push_back({rt::kNoHandle, "c0, c1, s0", "registers",
                          s.host->name + ": " + s.host->binds, BindingKind::Semantic});
  }
  // Annotations first (ResourceName, Function ...), so that --tex overrides them.
  ResourceOptions ro;
  ro.compile = compile;
  ro.search_dirs = compile.preprocess.include_dirs;
  s.resources = load_resources(*s.effect, renderer, ro);
  for (const std::string& w : s.resources.warnings)  // "PATH: message" as compilers write it
    diagnostics += path +
                   ": warning: " + (w.rfind(path + ": ", 0) == 0 ? w.substr(path.size() + 2) : w) +
                   "\n";
  for (const ResourceBinding& r : s.resources.report) {
    if (r.status == ResourceBinding::Status::Unnamed) continue;
    std::string what = r.status == ResourceBinding::Status::File ? r.path
                       : r.status == ResourceBinding::Status::Procedural
                           ? "procedural: " + r.requested
                           : "placeholder for " + r.requested + " (" + r.note + ")";
    s.bindings.push_back({r.parameter, r.name, "texture", what,
                          r.status == ResourceBinding::Status::Placeholder
                              ? BindingKind::Default
                              : BindingKind::Annotation});
  }
  for (const auto& [name, file] : options.textures)
    if (std::string e = s.bind_named_texture(name, file); !e.empty()) return fail(e);
  for (const auto& [name, value] : options.sets)
    if (std::string e = s.apply_set(name, value); !e.empty()) return fail(e);
  if (std::string e = s.fill_unbound_textures(diagnostics); !e.empty()) return fail(e);
  if (std::string e = s.load_script(diagnostics); !e.empty()) return fail(e);
  if (std::string e = s.load_mesh(diagnostics); !e.empty()) return fail(e);
  s.sas = SceneBindings::plan(*s.effect);
  s.report = s.sas.report();
  s.set_host_defaults(options);
  s.report.insert(s.report.end(), s.bindings.begin(), s.bindings.end());
  return scene;
}

std::string EffectScene::set_technique(const std::string& name) {
  Impl& s = *impl_;
  rt::Handle t =
      name.empty() ? s.effect->find_next_valid_technique() : s.effect->technique_by_name(name);
  if (t == rt::kNoHandle)
    return name.empty() ? "no valid technique in " + s.path
                        : "no technique named '" + name + "' in " + s.path;
  if (rt::Status st = s.effect->validate_technique(t); !st) return st.message;
  s.technique = t;
  s.options.technique = name;
  if (s.script) {  // the script runs the chosen technique from now on
    std::string ignored;
    s.script.reset();
    return s.load_script(ignored);
  }
  return "";
}

std::string EffectScene::render(rt::Texture& target, const FrameState& frame) {
  Impl& s = *impl_;
  rt::Renderer& r = s.renderer;
  if (std::string e = r.set_render_target(0, &target); !e.empty()) return e;
  if (std::string e = r.set_depth_stencil(target.width(), target.height()); !e.empty()) return e;
  // The standard semantics from this frame's camera, clock and viewport.
  SceneState state = SceneState::framing(s.center, s.radius, target.width(), target.height());
  state.camera = frame.camera;
  state.time = frame.time;
  state.elapsed = frame.elapsed;
  state.frame = s.frames_drawn;
  if (std::string e = s.sas.apply(*s.effect, state); !e.empty()) return e;
  r.clear(rt::kClearTarget | rt::kClearZBuffer | rt::kClearStencil, kBackground, 1.0f, 0);
  // A host sets its registers after the shader is bound (after BeginPass's commit).
  auto bind_host = [&]() -> std::string {
    return s.host ? bind_shader_host(*s.host, r, target.width(), target.height(), s.frames_drawn,
                                     frame.time)
                  : "";
  };
  ++s.frames_drawn;
  if (s.script) {
    Frame f;
    f.target = &target;
    f.geometry = [&](const DrawRequest& d) -> rt::Status {
      if (std::string e = bind_host(); !e.empty()) return rt::Status::fail(e);
      if (!s.mesh) return d.effect.draw_quad();
      return d.effect.draw_indexed_primitive(s.mesh->vertices, s.mesh->indices);
    };
    f.external = [&]() { return s.draw_external_scene(); };
    rt::Status st = s.script->run(f);
    return st ? "" : st.message;
  }
  rt::Status st = s.effect->set_technique(s.technique);
  uint32_t passes = 0;
  if (st) st = s.effect->begin(&passes);
  for (uint32_t p = 0; st && p < passes; ++p) {
    st = s.effect->begin_pass(p);
    if (std::string e = st ? bind_host() : ""; !e.empty()) st = rt::Status::fail(e);
    if (st) st = s.draw_pass_contents(p, std::nullopt);
    if (st) st = s.effect->end_pass();
  }
  if (st) st = s.effect->end();
  return st ? "" : st.message;
}

rt::Effect& EffectScene::effect() {
  return *impl_->effect;
}
rt::Handle EffectScene::technique() const {
  return impl_->technique;
}
const std::vector<Binding>& EffectScene::bindings() const {
  return impl_->report;
}
std::vector<std::string> EffectScene::source_files() const {
  return impl_->files;
}
hostmath::Vector3 EffectScene::mesh_center() const {
  return impl_->center;
}
float EffectScene::mesh_radius() const {
  return impl_->radius;
}

std::optional<uint32_t> sampler_stage(const rt::Effect& effect, const fx::Variable& sampler) {
  const std::string& reg = sampler.register_binding;
  size_t at = reg.find_last_of("sS");
  if (at != std::string::npos && at + 1 < reg.size() &&
      std::isdigit(static_cast<unsigned char>(reg[at + 1])))
    if (auto n = fx::parse_bounded_uint(reg.substr(at + 1), 15)) return *n;
  for (const auto& t : effect.compiled().techniques)
    for (const auto& pass : t.passes)
      if (pass)
        for (const fx::StageReflection* r : {&pass->vertex.reflection, &pass->pixel.reflection})
          for (const fx::SamplerBinding& b : r->samplers)
            if (b.name == sampler.name) return b.unit;
  return std::nullopt;
}

bool parse_set_value(const std::string& text, std::vector<float>& out) {
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "true" || item == "TRUE") {
      out.push_back(1);
      continue;
    }
    if (item == "false" || item == "FALSE") {
      out.push_back(0);
      continue;
    }
    char* end = nullptr;
    float v = std::strtof(item.c_str(), &end);
    if (item.empty() || *end != '\0') return false;
    out.push_back(v);
  }
  return !out.empty();
}

}  // namespace scene
