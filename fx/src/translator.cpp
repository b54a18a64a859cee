#include "fx/translator.h"


#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>

#include <nlohmann/json.hpp>

#include "compiler_process.h"
#include "fixed_function.h"
#include "fx/preprocessor.h"
#include "fx9/atomic_file.h"
#include "hlsl_emitter.h"
#include "load_caches.h"
#include "spirv_backends.h"

namespace fx {

// ---- reflection <-> JSON (for `fx9 translate --json` and tooling) ----

namespace {
const char* scalar_name(ScalarKind k) {
  switch (k) {
    case ScalarKind::Float:
      return "float";
    case ScalarKind::Int:
      return "int";
    case ScalarKind::Uint:
      return "uint";
    case ScalarKind::Bool:
      return "bool";
    case ScalarKind::Struct:
      return "struct";
  }
  return "";
}
ScalarKind scalar_from(const std::string& s) {
  if (s == "int") return ScalarKind::Int;
  if (s == "uint") return ScalarKind::Uint;
  if (s == "bool") return ScalarKind::Bool;
  if (s == "struct") return ScalarKind::Struct;
  return ScalarKind::Float;
}
}  // namespace

void to_json(nlohmann::json& j, const UniformField& f) {
  j = {{"name", f.name},
       {"scalar", scalar_name(f.scalar)},
       {"rows", f.rows},
       {"cols", f.cols},
       {"matrix", f.is_matrix},
       {"offset", f.offset},
       {"size", f.size},
       {"array_size", f.array_size},
       {"array_stride", f.array_stride},
       {"matrix_stride", f.matrix_stride},
       {"row_major", f.row_major},
       {"internal", f.internal}};
  if (!f.members.empty()) j["members"] = f.members;
}
void from_json(const nlohmann::json& j, UniformField& f) {
  f.name = j.at("name");
  f.scalar = scalar_from(j.at("scalar"));
  f.rows = j.at("rows");
  f.cols = j.at("cols");
  f.is_matrix = j.at("matrix");
  f.offset = j.at("offset");
  f.size = j.at("size");
  f.array_size = j.at("array_size");
  f.array_stride = j.at("array_stride");
  f.matrix_stride = j.at("matrix_stride");
  f.row_major = j.at("row_major");
  f.internal = j.at("internal");
  if (j.contains("members")) f.members = j.at("members").get<std::vector<UniformField>>();
}
void to_json(nlohmann::json& j, const StageReflection& r) {
  j = nlohmann::json::object();
  if (r.has_globals)
    j["uniform_block"] = {{"name", r.globals.name},
                          {"binding", r.globals.binding},
                          {"size", r.globals.size},
                          {"fields", r.globals.fields}};
  j["samplers"] = nlohmann::json::array();
  for (const auto& s : r.samplers)
    j["samplers"].push_back(
        {{"name", s.name}, {"type", s.glsl_type}, {"unit", s.unit}, {"array_size", s.array_size}});
  j["inputs"] = nlohmann::json::array();
  for (const auto& a : r.inputs)
    j["inputs"].push_back({{"semantic", a.semantic},
                           {"name", a.glsl_name},
                           {"location", a.location},
                           {"components", a.components}});
  auto varyings = [](const std::vector<Varying>& vs) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& v : vs) a.push_back({{"semantic", v.semantic}, {"name", v.glsl_name}});
    return a;
  };
  j["varyings_in"] = varyings(r.varyings_in);
  j["varyings_out"] = varyings(r.varyings_out);
  j["color_outputs"] = r.color_outputs;
  j["writes_depth"] = r.writes_depth;
}
void from_json(const nlohmann::json& j, StageReflection& r) {
  r = StageReflection{};
  if (j.contains("uniform_block")) {
    const auto& b = j.at("uniform_block");
    r.has_globals = true;
    r.globals.name = b.at("name");
    r.globals.binding = b.at("binding");
    r.globals.size = b.at("size");
    r.globals.fields = b.at("fields").get<std::vector<UniformField>>();
  }
  for (const auto& s : j.at("samplers"))
    r.samplers.push_back({s.at("name"), s.at("type"), s.at("unit"), s.at("array_size")});
  for (const auto& a : j.at("inputs"))
    r.inputs.push_back({a.at("semantic"), a.at("name"), a.at("location"), a.at("components")});
  for (const auto& v : j.at("varyings_in"))
    r.varyings_in.push_back({v.at("semantic"), v.at("name")});
  for (const auto& v : j.at("varyings_out"))
    r.varyings_out.push_back({v.at("semantic"), v.at("name")});
  r.color_outputs = j.at("color_outputs").get<std::vector<uint32_t>>();
  r.writes_depth = j.at("writes_depth");
}

// ---- the stage cache ----

namespace {

struct CacheEntry {
  std::string glsl;
  StageReflection reflection;
  std::vector<Diagnostic> warnings;
};

struct StageCache {
  std::mutex mutex;
  std::map<std::string, CacheEntry> entries;
  size_t hits = 0, misses = 0, disk_hits = 0, disk_writes = 0;
};

StageCache& cache() {
  static StageCache c;
  return c;
}

// What a compiled stage depends on: the exact HLSL glslang sees (preprocessed effect source
// re-emitted, wrapper included, so profile and compile arguments are in it), the stage, the
// options that change code generation, and the sampler units.
std::string cache_key(const StageSource& src, Stage stage, const TranslateOptions& o,
                      const std::vector<std::pair<std::string, uint32_t>>& units) {
  // Bump the version when fx9's GLSL or reflection for the same HLSL changes.
  std::string key = std::string("fx9-stage-cache-1|") + (stage == Stage::Vertex ? "vs|" : "ps|");
  key += o.validate_spirv ? "v" : "-";
  key += o.annotate ? "a" : "-";
  for (const auto& [name, unit] : units) key += "|" + name + "=" + std::to_string(unit);
  key += "\n" + src.text;
  return key;
}

// ---- the on-disk cache: one JSON file per stage, named by a hash of the key, holding the
// whole key so a hash collision is a miss. Files are written atomically (a temporary name,
// then a rename), so concurrent writers of the same entry leave one complete file. Stages
// with diagnostics are not stored: their locations belong to one compile's sources.

std::string fnv1a_hex(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::string disk_entry_path(const std::string& dir, const std::string& key) {
  return (std::filesystem::path(dir) / ("stage-" + fnv1a_hex(key) + ".json")).string();
}

std::optional<CacheEntry> read_disk_entry(const std::string& dir, const std::string& key) {
  auto text = read_text_file(disk_entry_path(dir, key));
  if (!text) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", 0) != 1 ||
      j.value("key", std::string()) != key)
    return std::nullopt;
  try {
    CacheEntry e;
    e.glsl = j.at("glsl");
    e.reflection = j.at("reflection").get<StageReflection>();
    return e;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a damaged entry is a miss
  }
}

bool write_disk_entry(const std::string& dir, const std::string& key, const CacheEntry& e) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  nlohmann::json j = {{"format", 1}, {"key", key}, {"glsl", e.glsl}, {"reflection", e.reflection}};
  return fx9::write_file_atomically(disk_entry_path(dir, key), j.dump());
}

// Copies HLSL-level facts the SPIR-V no longer has: matrix rows and columns as declared, bools.
void annotate_fields(const Effect& fx, StageReflection& r) {
  for (UniformField& f : r.globals.fields) {
    const Variable* v = fx.find_variable(f.name);
    if (!v || !v->type.is_numeric()) continue;
    f.rows = v->type.is_matrix ? v->type.rows : 1;
    f.cols = v->type.cols;
    f.is_matrix = v->type.is_matrix;
    if (v->type.base == BaseType::Bool) f.scalar = ScalarKind::Bool;
  }
}

struct ShaderChoice {
  const Expr* compile = nullptr;  // null: no shader (NULL or not assigned)
  bool assigned = false;
  SourceLoc loc;
};

std::optional<ShaderChoice> choose_shader(const Effect& fx, const Pass& pass, const char* state,
                                          const TranslateOptions& opt, Diagnostics& diags) {
  ShaderChoice choice;
  for (const StateAssignment& s : pass.states) {
    if (!iequals(s.name, state)) continue;
    choice = {};
    choice.assigned = true;
    choice.loc = s.loc;
    const Expr* e = s.value.get();
    if (e->kind == Expr::Kind::Null) continue;
    if (e->kind == Expr::Kind::Compile) {
      choice.compile = e;
      continue;
    }
    // A shader variable, or an element of a shader array chosen by a parameter expression.
    const Expr* base = e->kind == Expr::Kind::Index ? e->children[0].get() : e;
    const Variable* v = base->kind == Expr::Kind::Name ? fx.find_variable(base->text) : nullptr;
    bool shader_variable = v && (v->type.base == BaseType::VertexShader ||
                                 v->type.base == BaseType::PixelShader);
    if (!v || (!v->initializer && !shader_variable)) {
      diags.error(e->loc, "'" + expr_to_hlsl(*e) + "' does not name a compiled shader");
      return std::nullopt;
    }
    // A shader variable without an initializer (vertexshader vs_arr[2];) holds NULL until the
    // application sets it, as does an element past a shorter initializer list.
    const Expr* init = v->initializer.get();
    if (e->kind == Expr::Kind::Index) {
      const Expr& ix = *e->children[1];
      std::optional<double> index = eval_number(fx, ix, nullptr, &opt.parameter_value);
      if (!index) {
        diags.error(ix.loc, "the shader index '" + expr_to_hlsl(ix) +
                                "' has no value (give the parameters it uses a value)");
        return std::nullopt;
      }
      size_t size = v->array_dims.empty() ? 0 : v->array_dims[0];
      if (*index < 0 || size_t(*index) >= size) {
        // fxc compiles the effect; D3D9 fails the pass only if the index is still outside the
        // array when the pass is drawn (a host sets the parameter first): an error where a host
        // translates (parameter_value), else the nearest element, said in a warning.
        if (opt.parameter_value || size == 0) {
          diags.error(ix.loc, "shader index " + std::to_string(int64_t(*index)) +
                                  " is outside '" + v->name + "'");
          return std::nullopt;
        }
        size_t nearest = *index < 0 ? 0 : size - 1;
        diags.warning(ix.loc, "shader index " + std::to_string(int64_t(*index)) +
                                  " is outside '" + v->name + "' (" + std::to_string(size) +
                                  " elements) at the parameters' defaults; the pass draws only "
                                  "once it is in range (checked here with element " +
                                  std::to_string(nearest) + ")");
        index = double(nearest);
      }
      init = init && init->kind == Expr::Kind::InitList &&
                     size_t(*index) < init->children.size()
                 ? init->children[size_t(*index)].get()
                 : nullptr;
    }
    if (!init || init->kind == Expr::Kind::Null) continue;
    if (init->kind != Expr::Kind::Compile) {
      diags.error(e->loc, "'" + expr_to_hlsl(*e) + "' does not name a compiled shader");
      return std::nullopt;
    }
    choice.compile = init;
  }
  return choice;
}

std::optional<GlslOutput> compile_here(const StageSource& src, Stage stage, bool validate,
                                       const std::vector<std::pair<std::string, uint32_t>>& units,
                                       SourceLoc fallback, Diagnostics& diags, bool lines) {
  auto spirv = compile_hlsl_to_spirv(src, stage, validate, fallback, diags, lines);
  if (!spirv) return std::nullopt;
  return spirv_to_glsl(std::move(*spirv), stage, units, fallback, diags, lines);
}

// The same, with glslang in the compiler process (see compiler_process.h).
std::optional<GlslOutput> compile_isolated(const StageSource& src, Stage stage, bool validate,
                                           const std::vector<std::pair<std::string, uint32_t>>& units,
                                           SourceLoc fallback, Diagnostics& diags, bool lines) {
  std::string why;
  auto raw = compile_in_compiler_process(src.text, src.entry, stage, validate, why, lines);
  if (!raw) {
    diags.error(fallback, "the HLSL compiler (glslang) crashed on this shader (" + why +
                              "); look for malformed expressions in the functions this pass compiles");
    return std::nullopt;
  }
  auto spirv = finish_hlsl_compile(std::move(*raw), src, fallback, diags);
  if (!spirv) return std::nullopt;
  return spirv_to_glsl(std::move(*spirv), stage, units, fallback, diags, lines);
}

std::optional<StageProgram> compile_stage(
    const Effect& fx, const StageRequest& req, const TranslateOptions& opt,
    const std::vector<std::pair<std::string, uint32_t>>& units, Diagnostics& diags) {
  std::optional<StageSource> src = emit_stage_hlsl(fx, req, opt, diags);
  if (!src) return std::nullopt;
  StageProgram p;
  p.stage = req.stage;
  p.profile = req.compile ? req.compile->text : "generated";
  p.function = req.compile ? req.compile->name : "fx9_entry";
  p.hlsl = src->text;
  if (opt.hlsl_only) return p;
  SourceLoc fallback = req.compile ? req.compile->loc : req.pass_loc;
  std::string key;
  if (opt.use_cache) {
    key = cache_key(*src, req.stage, opt, units);
    StageCache& c = cache();
    std::lock_guard<std::mutex> lock(c.mutex);
    auto it = c.entries.find(key);
    if (it != c.entries.end()) {
      ++c.hits;
      p.glsl = it->second.glsl;
      p.reflection = it->second.reflection;
      p.from_cache = true;
      for (const Diagnostic& d : it->second.warnings) diags.add(d);
      return p;
    }
  }
  if (opt.use_cache && !opt.disk_cache_dir.empty()) {
    if (auto e = read_disk_entry(opt.disk_cache_dir, key)) {
      p.glsl = e->glsl;
      p.reflection = e->reflection;
      p.from_cache = true;
      StageCache& c = cache();
      std::lock_guard<std::mutex> lock(c.mutex);
      ++c.disk_hits;
      c.entries[key] = std::move(*e);
      return p;
    }
  }
  if (opt.use_cache) {
    StageCache& c = cache();
    std::lock_guard<std::mutex> lock(c.mutex);
    ++c.misses;
  }
  Diagnostics local;
  std::optional<GlslOutput> glsl =
      opt.isolate_compiler
          ? compile_isolated(*src, req.stage, opt.validate_spirv, units, fallback, local, opt.annotate)
          : compile_here(*src, req.stage, opt.validate_spirv, units, fallback, local, opt.annotate);
  diags.append(local);
  if (!glsl) return std::nullopt;
  p.glsl = std::move(glsl->glsl);
  p.reflection = std::move(glsl->reflection);
  p.spirv = std::move(glsl->spirv);
  if (opt.annotate) {
    for (const LineMap::Line& line : src->map.lines) p.hlsl_origins.push_back(line.origin);
    p.glsl = annotate_lines(p.glsl, p.hlsl_origins);
  }
  annotate_fields(fx, p.reflection);
  if (opt.use_cache) {
    CacheEntry entry{p.glsl, p.reflection, local.list()};
    bool stored = !opt.disk_cache_dir.empty() && local.list().empty() &&
                  write_disk_entry(opt.disk_cache_dir, key, entry);
    StageCache& c = cache();
    std::lock_guard<std::mutex> lock(c.mutex);
    if (stored) ++c.disk_writes;
    c.entries[key] = std::move(entry);
  }
  return p;
}

// The profile and function a `compile` names; validate_effect has checked both, so failure
// here means the effect was not validated.
bool resolve_compile(const Effect& fx, const Expr& compile, Profile& profile, const Function*& fn,
                     Diagnostics& diags) {
  auto p = parse_profile(compile.text);
  if (!p) {
    diags.error(compile.loc, "unknown shader profile '" + compile.text + "'");
    return false;
  }
  profile = *p;
  fn = compile_target(fx, compile);
  if (!fn) {
    diags.error(compile.name_loc, "unknown function '" + compile.name + "'");
    return false;
  }
  return true;
}

}  // namespace

CacheStats translation_cache_stats() {
  StageCache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  return {c.hits, c.misses, c.entries.size(), c.disk_hits, c.disk_writes};
}

void clear_translation_cache() {
  StageCache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  c.entries.clear();
  c.hits = c.misses = c.disk_hits = c.disk_writes = 0;
  clear_generated_parse_cache();
  clear_decompile_cache();
}

std::optional<PassProgram> translate_pass(const Effect& fx, size_t technique_index,
                                          size_t pass_index, const TranslateOptions& opt,
                                          Diagnostics& diags) {
  const Technique& tech = fx.techniques.at(technique_index);
  const Pass& pass = tech.passes.at(pass_index);
  auto vs = choose_shader(fx, pass, "VertexShader", opt, diags);
  auto ps = choose_shader(fx, pass, "PixelShader", opt, diags);
  if (!vs || !ps) return std::nullopt;
  // Texture units: the effect's samplers in declaration order; arrays take consecutive units.
  std::vector<std::pair<std::string, uint32_t>> units;
  uint32_t next_unit = 0;
  for (const Variable& v : fx.variables) {
    if (v.type.base != BaseType::Sampler || v.is_static()) continue;
    units.push_back({v.name, next_unit});
    next_unit += v.array_dims.empty() ? 1 : v.array_dims[0];
  }

  PassProgram out;
  out.technique = tech.name;
  out.pass = pass.name;
  StageRequest preq;
  preq.stage = Stage::Pixel;
  preq.compile = ps->compile;
  preq.pass_loc = pass.loc;
  std::vector<InterfaceLeaf> ps_inputs;
  if (ps->compile) {
    const Function* ps_fn = nullptr;
    if (!resolve_compile(fx, *ps->compile, preq.profile, ps_fn, diags)) return std::nullopt;
    if (!entry_interface(fx, *ps_fn, false, ps_inputs, diags)) return std::nullopt;
  }
  const ValueLookup* values = opt.parameter_value ? &opt.parameter_value : nullptr;
  bool ff_transform = !vs->compile && uses_fixed_function_transform(fx, pass, values);
  if (!ps->compile) {
    // PixelShader = NULL (or none): D3D9's texture stages, from the pass's states.
    out.generated_pixel = true;
    preq.profile = Profile{Stage::Pixel, 3, 0, "ps_3_0"};
    preq.pass = &pass;
    preq.values = values;
    preq.fixed_function_transform = ff_transform;
    for (const std::string& sem : fixed_function_pixel_inputs(fx, pass, values, ff_transform)) {
      InterfaceLeaf leaf;
      leaf.semantic = sem;
      leaf.type.base = BaseType::Float;
      leaf.type.cols = 4;
      ps_inputs.push_back(leaf);
    }
  }

  StageRequest vreq;
  vreq.stage = Stage::Vertex;
  vreq.pass_loc = pass.loc;
  std::set<std::string> vs_outputs;
  if (vs->compile) {
    vreq.compile = vs->compile;
    const Function* vs_fn = nullptr;
    if (!resolve_compile(fx, *vs->compile, vreq.profile, vs_fn, diags)) return std::nullopt;
    std::vector<InterfaceLeaf> vs_out;
    if (!entry_interface(fx, *vs_fn, true, vs_out, diags)) return std::nullopt;
    for (const InterfaceLeaf& l : vs_out) vs_outputs.insert(l.semantic);
  } else if (ff_transform) {
    out.generated_vertex = true;
    out.fixed_function_transform = true;
    vreq.profile = Profile{Stage::Vertex, 3, 0, "vs_3_0"};
    vreq.pass = &pass;
    vreq.values = values;
    vreq.fixed_function_transform = true;
    for (const InterfaceLeaf& l : ps_inputs) {
      bool known = l.semantic == "COLOR0" || l.semantic == "COLOR1" || l.semantic == "FOG0" ||
                   l.semantic.rfind("TEXCOORD", 0) == 0;
      if (!known || vs_outputs.count(l.semantic)) continue;
      vreq.fixed_function_outputs.push_back(l.semantic);
      vs_outputs.insert(l.semantic);
    }
  } else {
    out.generated_vertex = true;
    vreq.profile = Profile{Stage::Vertex, 3, 0, "vs_3_0"};
    if (out.generated_pixel) {
      // Pre-transformed vertices feeding the texture stages: their fog follows the pass's states.
      vreq.pass = &pass;
      vreq.values = values;
    }
    for (const InterfaceLeaf& l : ps_inputs) {
      if (std::find(vreq.passthrough_semantics.begin(), vreq.passthrough_semantics.end(),
                    l.semantic) == vreq.passthrough_semantics.end())
        vreq.passthrough_semantics.push_back(l.semantic);
      vs_outputs.insert(l.semantic);
    }
  }
  // D3D9 fogs vs/ps 1.x-2.x shaders after the pixel shader; a generated vertex stage then sends
  // FOG (the factor, or the depth under table fog), a vertex shader its oFog.
  bool ps_fogged = ps->compile && preq.profile.major < 3 && (!vs->compile || vreq.profile.major < 3) &&
                   fog_enabled(fx, pass, values);
  if (ps_fogged) {
    preq.fog_after_shader = true;
    preq.pass = &pass;
    preq.values = values;
    if (!vs->compile && !vs_outputs.count("FOG0")) {
      vs_outputs.insert("FOG0");
      if (ff_transform) {
        vreq.fixed_function_outputs.push_back("FOG0");
      } else {
        vreq.pass = &pass;
        vreq.values = values;
        vreq.passthrough_semantics.push_back("FOG0");
      }
    }
  }
  preq.after_vertex_shader = vs->compile != nullptr;
  preq.flat_colors = ps->compile && flat_shading(fx, pass, values);
  preq.available_varyings = vs_outputs;

  auto vprog = compile_stage(fx, vreq, opt, units, diags);
  // When the vertex stage failed, its outputs say nothing about the varyings: keep the pixel
  // stage's errors, drop its warnings about them.
  Diagnostics pixel_diags;
  auto pprog = compile_stage(fx, preq, opt, units, pixel_diags);
  for (const Diagnostic& d : pixel_diags.list())
    if (vprog || d.severity != Severity::Warning) diags.add(d);
  if (!vprog || !pprog) return std::nullopt;
  out.vertex = std::move(*vprog);
  out.pixel = std::move(*pprog);
  return out;
}

}  // namespace fx
