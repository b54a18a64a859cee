// fx9 translate: prints (or writes) each pass's GLSL and reflection.
// fx9 check: validates every technique; exits 1 with located errors.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "fx/effect_compiler.h"
#include "fx/targets.h"
#include "fx/validate.h"
#include "fx9/atomic_file.h"

namespace fx9_tools {

namespace {

fx::CompileOptions options_from(const EffectArgs& a) {
  fx::CompileOptions o;
  o.preprocess.include_dirs = a.include_dirs;
  for (const std::string& d : a.defines) o.preprocess.defines.push_back(fx::parse_define(d));
  if (!a.technique.empty()) o.technique = a.technique;
  if (!a.pass.empty()) o.pass = a.pass;
  if (!a.profile.empty() || !a.entry.empty())
    o.standalone = fx::CompileOptions::StandAlone{a.profile.empty() ? "ps_3_0" : a.profile,
                                                  a.entry.empty() ? "main" : a.entry};
  return o;
}

// The reflection, with the D3D9 register each uniform and sampler was declared with
// (register(c4), register(s0)): the slots a porter's SetShaderConstantF / SetTexture calls use.
nlohmann::json stage_json(const fx::StageProgram& s, const fx::Effect& fx) {
  nlohmann::json reflection = s.reflection;
  auto add_register = [&](nlohmann::json& item) {
    const fx::Variable* v = fx.find_variable(item.value("name", ""));
    if (v && !v->register_binding.empty()) item["register"] = v->register_binding;
  };
  if (reflection.contains("uniform_block"))
    for (nlohmann::json& f : reflection["uniform_block"]["fields"]) add_register(f);
  for (nlohmann::json& sampler : reflection["samplers"]) add_register(sampler);
  return {{"profile", s.profile},
          {"function", s.function},
          {"glsl", s.glsl},
          {"reflection", reflection}};
}

// A parameter's or annotation's value as numbers (initializer lists flattened, constructors
// too) or a string; null when it has none or it is not a constant (a sampler_state, a shader).
nlohmann::json value_json(const fx::Effect& fx, const fx::Expr* e) {
  if (!e) return nullptr;
  if (e->kind == fx::Expr::Kind::String) return e->text;
  std::vector<double> values;
  bool ok = true;
  auto flatten = [&](auto&& self, const fx::Expr& x) -> void {
    if (x.kind == fx::Expr::Kind::InitList || (x.kind == fx::Expr::Kind::Call && fx::builtin_type(x.text))) {
      for (const auto& c : x.children) self(self, *c);
      return;
    }
    if (auto v = fx::eval_number(fx, x, nullptr)) values.push_back(*v);
    else ok = false;
  };
  flatten(flatten, *e);
  if (!ok) return nullptr;
  return values;
}

// The effect's parameters as D3DX lists them (GetParameterDesc), the same for an effect and its
// compiled binary: generated ones (fx9...) left out.
nlohmann::json parameters_json(const fx::Effect& fx) {
  nlohmann::json a = nlohmann::json::array();
  for (const fx::Variable& v : fx.variables) {
    if (!v.is_parameter() || v.name.rfind("fx9", 0) == 0) continue;
    uint32_t elements = 0;
    for (uint32_t d : v.array_dims) elements = elements ? elements * d : d;
    nlohmann::json anns = nlohmann::json::array();
    for (const fx::Annotation& an : v.annotations)
      anns.push_back({{"name", an.name}, {"type", an.type.name}, {"value", value_json(fx, an.value.get())}});
    bool sampler_block = v.initializer && v.initializer->kind == fx::Expr::Kind::SamplerState;
    // Types as D3DX names them: case-free, a struct as "struct" (a binary keeps no struct names).
    std::string type = v.type.base == fx::BaseType::Struct ? "struct" : v.type.name;
    for (char& c : type) c = char(std::tolower(static_cast<unsigned char>(c)));
    a.push_back({{"name", v.name},
                 {"semantic", v.semantic},
                 {"type", type},
                 {"rows", v.type.rows},
                 {"columns", v.type.cols},
                 {"elements", elements},
                 {"shared", v.has_storage("shared")},
                 {"default", sampler_block ? nlohmann::json(nullptr) : value_json(fx, v.initializer.get())},
                 {"annotations", anns}});
  }
  return a;
}

nlohmann::json diagnostics_json(const fx::CompiledEffect& r) {
  nlohmann::json a = nlohmann::json::array();
  static const char* kSeverity[] = {"note", "warning", "error"};
  for (const fx::Diagnostic& d : r.diagnostics.list()) {
    nlohmann::json j = {{"severity", kSeverity[int(d.severity)]}, {"message", d.message}};
    if (d.loc.valid()) {
      j["file"] = r.sources.file(d.loc.file).path;
      j["line"] = d.loc.line;
      j["column"] = d.loc.col;
    }
    a.push_back(j);
  }
  return a;
}

std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return out.empty() ? "unnamed" : out;
}

struct TranslateArgs {
  EffectArgs effect;
  bool json = false;
  bool ast = false;
  bool hlsl = false;
  std::string out_dir;
  std::string target = "glsl450";
  bool annotate = false;
};

// translate -o: every (name, content) into `dir`, each file whole or not at all; exit code 2
// (I/O) when one cannot be written.
int write_outputs(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files,
                  const std::string& effect_file) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  for (const auto& [name, data] : files) {
    std::string path = (std::filesystem::path(dir) / name).string();
    if (!fx9::write_file_atomically(path, data)) {
      std::cerr << "fx9: error: cannot write '" << path << "'\n";
      return 2;
    }
  }
  std::cout << effect_file << ": " << files.size() << " files written to " << dir << "\n";
  return 0;
}

// The host's conventions as comments after a GLSL #version line (which must come first), or
// at the top of other sources.
std::string with_conventions(const fx::TargetStage& t) {
  std::string header;
  for (const std::string& c : t.host_conventions) header += "// fx9 host: " + c + "\n";
  if (t.text.rfind("#version", 0) == 0) {
    size_t eol = t.text.find('\n') + 1;
    return t.text.substr(0, eol) + header + t.text.substr(eol);
  }
  return header + t.text;
}

// SPIR-V words as bytes, little-endian as the format stores them.
std::string spirv_bytes(const std::vector<uint32_t>& words) {
  std::string out;
  for (uint32_t w : words)
    for (int b = 0; b < 4; ++b) out += char((w >> (8 * b)) & 0xff);
  return out;
}

// fx9 translate --target other than glsl450: every pass's stages cross-compiled, listed on
// stdout or written to -o with the conventions in <effect>.json.
int run_translate_target(const TranslateArgs& a, fx::Target target) {
  if (target == fx::Target::Spirv && a.out_dir.empty())
    return fail("--target spirv writes binary modules: give -o DIR");
  fx::CompileOptions options = options_from(a.effect);
  options.translate.use_cache = false;  // cached stages keep no SPIR-V
  options.translate.annotate = a.annotate;
  auto result = fx::compile_effect_file(a.effect.file, options);
  std::cerr << result->format_diagnostics();
  if (!result->ok()) return result->effect ? 1 : 2;
  const fx::Effect& fx = *result->effect;
  std::string stem = sanitize(std::filesystem::path(a.effect.file).stem().string());
  nlohmann::json doc = {{"file", a.effect.file},
                        {"target", fx::target_name(target)},
                        {"passes", nlohmann::json::array()}};
  std::vector<std::pair<std::string, std::string>> files;
  std::string listing;
  for (const fx::TechniqueResult& t : result->techniques) {
    const fx::Technique* tech = fx.find_technique(t.name);
    for (size_t p = 0; p < t.passes.size(); ++p) {
      if (!t.passes[p]) continue;
      std::string pass_name = tech ? tech->passes[p].name : std::to_string(p);
      std::string base = stem + "." + sanitize(t.name) + "." + sanitize(pass_name);
      nlohmann::json pj = {{"technique", t.name}, {"pass", pass_name}};
      for (const fx::StageProgram* stage : {&t.passes[p]->vertex, &t.passes[p]->pixel}) {
        std::string error;
        auto out = fx::cross_compile(*stage, target, error);
        if (!out)
          return fail(a.effect.file + ": technique '" + t.name + "' pass '" + pass_name + "' " +
                      (stage->stage == fx::Stage::Vertex ? "vertex" : "pixel") + " stage: " +
                      error);
        const char* key = stage->stage == fx::Stage::Vertex ? "vertex" : "pixel";
        pj[key] = {{"file", base + out->extension}, {"host_conventions", out->host_conventions}};
        files.push_back({base + out->extension,
                         target == fx::Target::Spirv
                             ? spirv_bytes(out->binary)
                             : fx::name_sources(with_conventions(*out), result->sources)});
        listing += "// ---- technique " + t.name + ", pass " + pass_name + ", " + key + " (" +
                   fx::target_name(target) + ") ----\n" + files.back().second + "\n";
      }
      doc["passes"].push_back(pj);
    }
  }
  if (a.out_dir.empty()) {
    std::cout << (a.json ? doc.dump(2) + "\n" : listing);
    return 0;
  }
  files.push_back({stem + "." + fx::target_name(target) + ".json", doc.dump(2) + "\n"});
  return write_outputs(a.out_dir, files, a.effect.file);
}

int run_translate(const TranslateArgs& a) {
  fx::Target target;
  if (!fx::parse_target(a.target, target))
    return fail("unknown --target '" + a.target + "' (expected " + fx::target_names() + ")");
  if ((target != fx::Target::Glsl450 || a.annotate) && !a.ast && !a.hlsl)
    return run_translate_target(a, target);
  auto result = fx::compile_effect_file(a.effect.file, options_from(a.effect));
  std::cerr << result->format_diagnostics();
  if (!result->ok()) return result->effect ? 1 : 2;
  const fx::Effect& fx = *result->effect;
  if (a.ast) {
    std::cout << fx::dump_ast(fx);
    return 0;
  }
  nlohmann::json doc = {{"file", a.effect.file},
                        {"parameters", parameters_json(fx)},
                        {"techniques", nlohmann::json::array()}};
  std::vector<std::pair<std::string, std::string>> files;
  std::string stem = sanitize(std::filesystem::path(a.effect.file).stem().string());
  for (const fx::TechniqueResult& t : result->techniques) {
    nlohmann::json tj = {{"name", t.name}, {"valid", t.valid}, {"passes", nlohmann::json::array()}};
    const fx::Technique* tech = fx.find_technique(t.name);
    for (size_t p = 0; p < t.passes.size(); ++p) {
      if (!t.passes[p]) continue;
      const fx::PassProgram& prog = *t.passes[p];
      std::string pass_name = tech ? tech->passes[p].name : "";
      tj["passes"].push_back({{"name", pass_name},
                              {"index", p},
                              {"generated_vertex_shader", prog.generated_vertex},
                              {"generated_pixel_shader", prog.generated_pixel},
                              {"vertex", stage_json(prog.vertex, fx)},
                              {"pixel", stage_json(prog.pixel, fx)}});
      std::string base = stem + "." + sanitize(t.name) + "." +
                         (pass_name.empty() ? std::to_string(p) : sanitize(pass_name));
      files.push_back({base + ".vert", prog.vertex.glsl});
      files.push_back({base + ".frag", prog.pixel.glsl});
    }
    doc["techniques"].push_back(tj);
  }
  doc["diagnostics"] = diagnostics_json(*result);
  if (!a.out_dir.empty()) {
    files.push_back({stem + ".json", doc.dump(2) + "\n"});
    return write_outputs(a.out_dir, files, a.effect.file);
  }
  std::cout << (a.json ? doc.dump(2) + "\n" : fx::format_listing(*result, a.hlsl));
  return 0;
}

}  // namespace

void register_translate(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TranslateArgs>();
  CLI::App* cmd = app.add_subcommand("translate", "print each pass's GLSL 4.50 and reflection");
  add_effect_args(*cmd, args->effect);
  cmd->add_flag("--json", args->json, "print GLSL and reflection as JSON");
  cmd->add_flag("--ast", args->ast, "print the parsed effect instead");
  cmd->add_flag("--hlsl", args->hlsl, "print the HLSL fx9 hands to glslang instead of GLSL");
  cmd->add_option("-o,--out-dir", args->out_dir,
                  "write <effect>.<technique>.<pass>.vert/.frag and .json here");
  cmd->add_flag("--annotate", args->annotate,
               "comments naming the .fx file and line each block of statements came from");
  cmd->add_option("--target", args->target,
                  "glsl450 (the runtime's, default), glsl330, es300, es100, spirv (Vulkan), msl "
                  "or hlsl (Shader Model 5)");
  cmd->callback([args, &exit_code] { exit_code = run_translate(*args); });
}

namespace {

struct CheckArgs {
  EffectArgs effect;  // effect.file unused: the files come from `paths`
  std::vector<std::string> paths;
  bool json = false;
  unsigned jobs = 1;
  std::string cache_dir;
  bool no_cache = false;
};

// Effects named on the command line, and the .fx files under named folders (sorted).
std::vector<std::string> effect_files(const std::vector<std::string>& paths, bool shaders,
                                      std::string& error) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (!fs::is_directory(p, ec)) {
      out.push_back(p);
      continue;
    }
    std::vector<std::string> found;
    for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
      std::string ext = it->path().extension().string();
      for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
      bool wanted = shaders ? (ext == ".hlsl" || ext == ".vsh" || ext == ".psh") : ext == ".fx";
      // Without a profile, .vsh/.psh files written in assembly are shaders of their own.
      if (!shaders && (ext == ".vsh" || ext == ".psh") && it->is_regular_file(ec))
        if (auto text = fx::read_text_file(it->path().string()))
          wanted = !fx::assembly_version(fx::decode_source_text(*text)).empty();
      if (it->is_regular_file(ec) && wanted) found.push_back(it->path().string());
    }
    if (ec) error = "cannot read folder '" + p + "': " + ec.message();
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

// $XDG_CACHE_HOME/fx9, else ~/.cache/fx9; empty when neither is known.
std::string default_cache_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return (std::filesystem::path(x) / "fx9").string();
  if (const char* h = std::getenv("HOME"); h && *h)
    return (std::filesystem::path(h) / ".cache" / "fx9").string();
  return "";
}

nlohmann::json check_json(const std::string& file, const fx::CompiledEffect& r) {
  nlohmann::json techniques = nlohmann::json::array();
  for (const fx::TechniqueResult& t : r.techniques) {
    nlohmann::json passes = nlohmann::json::array();
    const fx::Technique* tech = r.effect ? r.effect->find_technique(t.name) : nullptr;
    for (size_t p = 0; p < t.passes.size(); ++p) {
      nlohmann::json pj = {{"index", p},
                           {"name", tech && p < tech->passes.size() ? tech->passes[p].name : ""},
                           {"translated", t.passes[p].has_value()}};
      if (t.passes[p]) {
        pj["vertex"] = {{"profile", t.passes[p]->vertex.profile},
                        {"function", t.passes[p]->vertex.function}};
        pj["pixel"] = {{"profile", t.passes[p]->pixel.profile},
                       {"function", t.passes[p]->pixel.function}};
      }
      passes.push_back(pj);
    }
    techniques.push_back({{"name", t.name}, {"valid", t.valid}, {"passes", passes}});
  }
  return {{"file", file},
          {"readable", r.effect != nullptr},
          {"clean", r.ok()},
          {"errors", r.diagnostics.error_count()},
          {"parameters", r.effect ? parameters_json(*r.effect) : nlohmann::json::array()},
          {"techniques", techniques},
          {"diagnostics", diagnostics_json(r)}};
}

int run_check(const CheckArgs& a) {
  std::string error;
  bool shaders = !a.effect.profile.empty() || !a.effect.entry.empty();
  std::vector<std::string> files = effect_files(a.paths, shaders, error);
  if (!error.empty()) {
    std::cerr << "fx9: error: " << error << "\n";
    return 2;
  }
  if (files.empty()) {
    std::cerr << "fx9: error: no " << (shaders ? ".hlsl/.vsh/.psh" : ".fx") << " files in "
              << a.paths.front() << "\n";
    return 2;
  }
  fx::CompileOptions options = options_from(a.effect);
  if (!a.no_cache) options.translate.disk_cache_dir = a.cache_dir.empty() ? default_cache_dir() : a.cache_dir;
  std::vector<std::unique_ptr<fx::CompiledEffect>> results(files.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next++) < files.size();) {
      results[i] = fx::compile_effect_file(files[i], options);
      // A file of shaders with no technique is checked as fx9 run draws it (scene's
      // EffectScene): main() as a ps_3_0 pixel shader.
      if (auto as_shader = fx::standalone_main_options(*results[i], options)) {
        results[i] = fx::compile_effect_file(files[i], *as_shader);
        results[i]->diagnostics.note({}, files[i] +
                                             ": no technique: main() checked as a ps_3_0 "
                                             "pixel shader, as fx9 run draws it (--profile "
                                             "and --entry choose otherwise)");
      }
    }
  };
  unsigned jobs = a.jobs ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = unsigned(std::min<size_t>(jobs, files.size()));
  std::vector<std::thread> workers;
  for (unsigned j = 1; j < jobs; ++j) workers.emplace_back(work);
  work();
  for (std::thread& t : workers) t.join();

  size_t clean = 0;
  bool unreadable = false;
  nlohmann::json doc = nlohmann::json::array();
  for (size_t i = 0; i < files.size(); ++i) {
    const fx::CompiledEffect& r = *results[i];
    clean += r.ok() ? 1 : 0;
    unreadable = unreadable || !r.effect;
    if (a.json) {
      doc.push_back(check_json(files[i], r));
      continue;
    }
    std::cerr << r.format_diagnostics();
    size_t valid = 0;
    for (const auto& t : r.techniques) valid += t.valid ? 1 : 0;
    std::cout << files[i] << ": " << valid << " of " << r.techniques.size()
              << " techniques valid, " << r.diagnostics.error_count() << " errors\n";
  }
  if (a.json)
    std::cout << nlohmann::json{{"files", doc}, {"clean", clean}, {"total", files.size()}}.dump(2)
              << "\n";
  else if (files.size() > 1)
    std::cout << clean << " of " << files.size() << " effects clean\n";
  if (unreadable) return 2;
  return clean == files.size() ? 0 : 1;
}

}  // namespace

void register_check(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check", "validate every technique of effects (files or folders); exit 1 with located errors");
  cmd->add_option("effects", args->paths, "effect files (.fx) or folders (searched for .fx)")
      ->required();
  cmd->add_option("-D,--define", args->effect.defines, "define a macro: NAME or NAME=VALUE")
      ->take_all();
  cmd->add_option("-I,--include", args->effect.include_dirs, "add a directory for #include")
      ->take_all();
  cmd->add_option("-t,--technique", args->effect.technique, "only this technique");
  cmd->add_option("-p,--pass", args->effect.pass, "only this pass (with or without -t)");
  add_standalone_args(*cmd, args->effect);
  cmd->add_flag("--json", args->json, "print per-file results as JSON");
  cmd->add_option("-j,--jobs", args->jobs, "check this many files at once (0: one per core)")
      ->default_val(1);
  cmd->add_option("--cache-dir", args->cache_dir,
                  "keep compiled shaders here (default $XDG_CACHE_HOME/fx9 or ~/.cache/fx9)");
  cmd->add_flag("--no-cache", args->no_cache, "compile everything, keep nothing on disk");
  cmd->callback([args, &exit_code] { exit_code = run_check(*args); });
}

}  // namespace fx9_tools
