#include "fx/effect_compiler.h"

#include <cctype>
#include <cstdlib>
#include <optional>

#include "fx/binary.h"
#include "fx/validate.h"

#include <filesystem>

namespace fx {

namespace {

void compile_loaded(CompiledEffect& out, uint32_t main_file, const CompileOptions& options) {
  std::vector<Token> tokens =
      preprocess(out.sources, main_file, options.preprocess, out.diagnostics);
  // Lexical and preprocessor errors would only cascade into parse errors: stop here.
  if (out.diagnostics.has_errors()) {
    out.effect = std::make_unique<Effect>();
    return;
  }
  ParseOptions parse_options;
  parse_options.standalone = options.standalone.has_value();
  parse_options.effect_file = main_file;
  out.effect = parse(std::move(tokens), out.diagnostics, parse_options);
  if (out.diagnostics.has_errors()) return;
  if (!validate_effect(*out.effect, out.diagnostics)) return;
  if (options.technique && !out.effect->find_technique(*options.technique)) {
    out.diagnostics.error({}, "no technique named '" + *options.technique + "'");
    return;
  }
  for (size_t t = 0; t < out.effect->techniques.size(); ++t) {
    const Technique& tech = out.effect->techniques[t];
    if (options.technique && tech.name != *options.technique) continue;
    TechniqueResult result;
    result.name = tech.name;
    result.valid = true;
    bool pass_found = !options.pass;
    for (size_t p = 0; p < tech.passes.size(); ++p) {
      if (options.pass && tech.passes[p].name != *options.pass) {
        result.passes.emplace_back();
        continue;
      }
      pass_found = true;
      if (!options.translate_passes) {
        result.passes.emplace_back();
        continue;
      }
      auto program = translate_pass(*out.effect, t, p, options.translate, out.diagnostics);
      result.valid = result.valid && program.has_value();
      result.passes.push_back(std::move(program));
    }
    if (!pass_found)
      out.diagnostics.error(
          tech.loc, "technique '" + tech.name + "' has no pass named '" + *options.pass + "'");
    out.techniques.push_back(std::move(result));
  }
}

// fxc turns the uniform parameters of a stand-alone entry point (Torque's and OGRE's
// `uniform sampler2D map : register(s0)`, `uniform float4x4 worldViewProj`) into constants named
// like the parameters. The generated effect declares them as globals and passes them to the
// entry point; `args` gets the argument list. Parse errors are left to the real compile.
std::string entry_uniform_globals(const std::string& path, const std::string& text,
                                  const std::string& entry, const CompileOptions& options,
                                  std::string& args) {
  SourceManager sources;
  Diagnostics scratch;
  uint32_t id = sources.add(path, text);
  std::vector<Token> tokens = preprocess(sources, id, options.preprocess, scratch);
  if (scratch.has_errors()) return "";
  ParseOptions parse_options;
  parse_options.standalone = true;
  parse_options.effect_file = uint32_t(-1);  // the shader file alone: no technique of fx9's
  std::unique_ptr<Effect> fx = parse(std::move(tokens), scratch, parse_options);
  if (!fx) return "";
  const Function* fn = nullptr;
  for (const Function& f : fx->functions)
    if (f.name == entry && f.is_definition) fn = &f;
  if (!fn) return "";
  std::string globals;
  for (const Param& p : fn->params) {
    if (!p.is_uniform()) continue;
    args += (args.empty() ? "" : ", ") + p.name;
    if (fx->find_variable(p.name)) continue;  // a global of that name already: fxc uses it too
    globals += "uniform " + spell_tokens(*fx, p.type_tokens) + " " + p.name;
    for (uint32_t d : p.array_dims) globals += "[" + std::to_string(d) + "]";
    if (!p.semantic.empty()) globals += " : " + p.semantic;
    if (!p.register_binding.empty()) globals += " : register(" + p.register_binding + ")";
    if (p.has_default) globals += " = " + spell_tokens(*fx, p.default_tokens);
    globals += ";\n";
  }
  return globals;
}

// `#include "<path>"` with the path made absolute and quoted, for the generated effects that
// wrap a stand-alone file (so the user's file keeps its name, lines and relative includes).
std::string include_directive(const std::string& path) {
  std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
  std::string quoted;
  for (char c : absolute) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return "#include \"" + quoted + "\"\n";
}

// The shader file (`text`, as read) is included by a generated effect that compiles its entry
// point, so every diagnostic lands in the user's file.
std::unique_ptr<CompiledEffect> compile_standalone_shader(const std::string& path,
                                                          const std::optional<std::string>& text,
                                                          const CompileOptions& options) {
  auto out = std::make_unique<CompiledEffect>();
  const CompileOptions::StandAlone& sa = *options.standalone;
  auto profile = parse_profile(sa.profile);
  if (!profile) {
    out->diagnostics.error({}, "unknown shader profile '" + sa.profile +
                                   "' (expected vs_1_1..vs_3_0, ps_2_0..ps_3_0 or a *_4_0_level_9_x)");
    return out;
  }
  if (!text) {
    out->diagnostics.error({}, "cannot read shader file '" + path + "'");
    return out;
  }
  const char* state = profile->stage == Stage::Vertex ? "VertexShader" : "PixelShader";
  std::string args;
  std::string effect = include_directive(path) +
                       entry_uniform_globals(path, *text, sa.entry, options, args) +
                       "technique standalone { pass p0 { " + state + " = compile " + sa.profile +
                       " " + sa.entry + "(" + args + "); } }\n";
  uint32_t id = out->sources.add("<fx9 --profile " + sa.profile + " --entry " + sa.entry + ">",
                                 std::move(effect));
  compile_loaded(*out, id, options);
  return out;
}

// A stand-alone assembly file (.vsh / .psh) whose text starts with `version` is one pass: the
// generated effect includes it inside an asm block of the state the version names, so errors
// keep the user's file, line and column.
std::unique_ptr<CompiledEffect> compile_assembly_file(const std::string& path, const std::string& version,
                                                      const CompileOptions& options) {
  auto out = std::make_unique<CompiledEffect>();
  bool vertex = version[0] == 'v' || version[0] == 'V';
  std::string effect = std::string("technique assembly { pass p0 { ") + (vertex ? "VertexShader" : "PixelShader") +
                       " = asm {\n" + include_directive(path) + "}; } }\n";
  uint32_t id = out->sources.add("<fx9 assembly " + path + ">", std::move(effect));
  compile_loaded(*out, id, options);
  return out;
}

// A compiled effect or shader: its source as fx9 reconstructs it (fx/binary.h) compiles under
// "<path> (decompiled)", so diagnostics point into the text `fx9 disasm` prints.
std::unique_ptr<CompiledEffect> compile_binary(const std::string& path, const std::string& bytes,
                                               const CompileOptions& options) {
  auto out = std::make_unique<CompiledEffect>();
  std::string source, error;
  if (!binary_to_effect_source(bytes, path, source, error)) {
    out->effect = std::make_unique<Effect>();  // read, but malformed: an error in the effect (exit 1)
    out->diagnostics.error({}, path + ": " + error);
    return out;
  }
  uint32_t id = out->sources.add(path + " (decompiled)", std::move(source));
  compile_loaded(*out, id, options);
  return out;
}

}  // namespace

std::string format_listing(const CompiledEffect& result, bool hlsl) {
  std::string text;
  for (const TechniqueResult& t : result.techniques) {
    const Technique* tech = result.effect ? result.effect->find_technique(t.name) : nullptr;
    for (size_t p = 0; p < t.passes.size(); ++p) {
      if (!t.passes[p]) continue;
      const PassProgram& prog = *t.passes[p];
      std::string pass_name =
          tech && !tech->passes[p].name.empty() ? tech->passes[p].name : std::to_string(p);
      std::string title = "technique " + (t.name.empty() ? std::string("<unnamed>") : t.name) +
                          ", pass " + pass_name;
      for (const StageProgram* s : {&prog.vertex, &prog.pixel}) {
        text += "// ==== " + title + ": " + (s == &prog.vertex ? "vertex" : "pixel") + " (" +
                s->profile + " " + s->function + ")\n";
        text += hlsl ? s->hlsl : s->glsl;
      }
    }
  }
  return text;
}

std::optional<CompileOptions> standalone_main_options(const CompiledEffect& result,
                                                      const CompileOptions& options) {
  if (options.standalone || !result.ok() || !result.effect || !result.techniques.empty() ||
      result.effect->find_functions("main").empty())
    return std::nullopt;
  CompileOptions as_shader = options;
  as_shader.standalone = CompileOptions::StandAlone{"ps_3_0", "main"};
  return as_shader;
}

std::unique_ptr<CompiledEffect> compile_effect_file(const std::string& path,
                                                    const CompileOptions& options) {
  auto text =
      options.preprocess.read_file ? options.preprocess.read_file(path) : read_text_file(path);
  // A compiled effect or shader (recognised by its magic, whatever the file is called) becomes
  // effect source first; a binary fx9 does not read is named, not echoed.
  if (text && detect_binary(*text) != BinaryFormat::None) return compile_binary(path, *text, options);
  if (text)
    if (std::string what = describe_foreign_binary(*text); !what.empty()) {
      auto out = std::make_unique<CompiledEffect>();
      out->effect = std::make_unique<Effect>();
      out->diagnostics.error({}, path + ": not an effect: it looks like " + what);
      return out;
    }
  // A .vsh/.psh in assembly (it starts with its version) is one pass, with or without /T.
  if (text)
    if (std::string version = assembly_version(decode_source_text(*text)); !version.empty())
      return compile_assembly_file(path, version, options);
  if (options.standalone) return compile_standalone_shader(path, text, options);
  auto out = std::make_unique<CompiledEffect>();
  if (!text) {
    out->diagnostics.error({}, "cannot read effect file '" + path + "'");
    return out;
  }
  uint32_t id = out->sources.add(path, std::move(*text));
  compile_loaded(*out, id, options);
  return out;
}

std::unique_ptr<CompiledEffect> compile_effect_source(const std::string& name, std::string text,
                                                      const CompileOptions& options) {
  if (detect_binary(text) != BinaryFormat::None) return compile_binary(name, text, options);
  auto out = std::make_unique<CompiledEffect>();
  if (std::string what = describe_foreign_binary(text); !what.empty()) {
    out->effect = std::make_unique<Effect>();
    out->diagnostics.error({}, name + ": not an effect: it looks like " + what);
    return out;
  }
  uint32_t id = out->sources.add(name, std::move(text));
  compile_loaded(*out, id, options);
  return out;
}

std::string name_sources(const std::string& text, const SourceManager& sources) {
  static const std::string kMark = "// source: #";
  std::string out;
  size_t at = 0;
  for (size_t hit; (hit = text.find(kMark, at)) != std::string::npos;) {
    size_t digits = hit + kMark.size(), colon = text.find(':', digits);
    out += text.substr(at, digits - 1 - at);  // up to the '#'
    at = digits;
    if (colon == std::string::npos) break;
    uint32_t id = uint32_t(std::strtoul(text.c_str() + digits, nullptr, 10));
    if (id < sources.size()) {
      out += sources.file(id).path;
      at = colon;
    } else {
      out += "#";  // not a file of this effect: left as it was
    }
  }
  return out + text.substr(at);
}

}  // namespace fx
