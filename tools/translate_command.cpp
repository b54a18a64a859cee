// fx9 translate: prints (or writes) each pass's GLSL and reflection.
// fx9 check: validates every technique; exits 1 with located errors.
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "fx/effect_compiler.h"
#include "fx9/atomic_file.h"

namespace fx9_tools {

namespace {

fx::CompileOptions options_from(const EffectArgs& a) {
  fx::CompileOptions o;
  o.preprocess.include_dirs = a.include_dirs;
  for (const std::string& d : a.defines) o.preprocess.defines.push_back(fx::parse_define(d));
  if (!a.technique.empty()) o.technique = a.technique;
  if (!a.pass.empty()) o.pass = a.pass;
  return o;
}

nlohmann::json stage_json(const fx::StageProgram& s) {
  return {{"profile", s.profile},
          {"function", s.function},
          {"glsl", s.glsl},
          {"reflection", s.reflection}};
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
};

int run_translate(const TranslateArgs& a) {
  auto result = fx::compile_effect_file(a.effect.file, options_from(a.effect));
  std::cerr << result->format_diagnostics();
  if (!result->ok()) return result->effect ? 1 : 2;
  const fx::Effect& fx = *result->effect;
  if (a.ast) {
    std::cout << fx::dump_ast(fx);
    return 0;
  }
  nlohmann::json doc = {{"file", a.effect.file}, {"techniques", nlohmann::json::array()}};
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
                              {"vertex", stage_json(prog.vertex)},
                              {"pixel", stage_json(prog.pixel)}});
      std::string base = stem + "." + sanitize(t.name) + "." +
                         (pass_name.empty() ? std::to_string(p) : sanitize(pass_name));
      files.push_back({base + ".vert", prog.vertex.glsl});
      files.push_back({base + ".frag", prog.pixel.glsl});
    }
    doc["techniques"].push_back(tj);
  }
  doc["diagnostics"] = diagnostics_json(*result);
  if (!a.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out_dir, ec);
    files.push_back({stem + ".json", doc.dump(2) + "\n"});
    for (const auto& [name, data] : files) {
      std::string path = (std::filesystem::path(a.out_dir) / name).string();
      if (!fx9::write_file_atomically(path, data)) {
        std::cerr << "fx9: error: cannot write '" << path << "'\n";
        return 2;
      }
    }
    std::cout << a.effect.file << ": " << files.size() << " files written to " << a.out_dir << "\n";
    return 0;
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
  cmd->callback([args, &exit_code] { exit_code = run_translate(*args); });
}

void register_check(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<EffectArgs>();
  CLI::App* cmd =
      app.add_subcommand("check", "validate every technique; exit 1 with located errors");
  add_effect_args(*cmd, *args);
  cmd->callback([args, &exit_code] {
    auto result = fx::compile_effect_file(args->file, options_from(*args));
    std::cerr << result->format_diagnostics();
    if (!result->effect) {
      exit_code = 2;
      return;
    }
    size_t valid = 0;
    for (const auto& t : result->techniques) valid += t.valid ? 1 : 0;
    std::cout << args->file << ": " << valid << " of " << result->techniques.size()
              << " techniques valid, " << result->diagnostics.error_count() << " errors\n";
    exit_code = result->ok() ? 0 : 1;
  });
}

}  // namespace fx9_tools
