#include <cctype>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>
#include <regex>
#include <sstream>

#include <spirv-tools/libspirv.hpp>

#include "spirv_backends.h"

namespace fx {

namespace {

void init_glslang() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

// glslang messages look like "ERROR: fx9:12: 'name' : undeclared identifier".
void map_log(const std::string& log, const StageSource& source, SourceLoc fallback,
             Diagnostics& diags, bool warnings) {
  static const std::regex kLine(R"(^(ERROR|WARNING): (?:[^:]*):(\d+): (.*)$)");
  static const std::regex kToken(R"('([^']*)')");
  static const std::regex kFollowOn(R"(^'[^']*' : Expected)");
  static const std::regex kTokenColon(R"(^('[^']*') :\s+)");
  static const std::regex kSpaces(R"(\s+)");
  std::istringstream in(log);
  std::string line;
  bool reported = false;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, kLine)) {
      // "ERROR: N compilation errors" and similar summaries carry no location.
      if (line.rfind("ERROR: ", 0) == 0 && line.find("compilation errors") == std::string::npos &&
          line.find("No code generated") == std::string::npos)
        diags.error(fallback, "HLSL compiler: " + line.substr(7));
      continue;
    }
    bool is_error = m[1] == "ERROR";
    if (!is_error && !warnings) continue;
    uint32_t gen_line = uint32_t(std::stoul(m[2]));
    std::string message = m[3];
    std::smatch t;
    std::string token;
    if (std::regex_search(message, t, kToken)) token = t[1];
    SourceLoc loc = source.map.locate(gen_line, token);
    if (!loc.valid()) loc = fallback;
    // glslang's HLSL parser follows a real error with generic ones; the first says it all.
    if (is_error && reported &&
        (std::regex_search(message, kFollowOn) ||
         message.find("Could not perform requested binary operation") != std::string::npos ||
         message.find("compilation terminated") != std::string::npos))
      continue;
    // "'x' :  message" -> "'x': message"
    std::string text = std::regex_replace(message, kTokenColon, "$1: ");
    text = std::regex_replace(text, kSpaces, " ");
    while (text.size() && text.back() == ' ') text.pop_back();
    reported = reported || is_error;
    if (is_error)
      diags.error(loc, text);
    else
      diags.warning(loc, text);
  }
}

}  // namespace

RawCompile compile_hlsl_raw(const std::string& source, const std::string& entry, Stage stage,
                            bool validate, bool debug_lines) {
  init_glslang();
  RawCompile r;
  EShLanguage lang = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(lang);
  const char* text = source.c_str();
  const char* name = "fx9";
  int length = int(source.size());
  shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
  shader.setEntryPoint("main");
  shader.setSourceEntryPoint(entry.c_str());
  shader.setEnvInput(glslang::EShSourceHlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  shader.setEnvTargetHlslFunctionality1();  // keeps each interface variable's semantic
  shader.setAutoMapBindings(true);
  shader.setAutoMapLocations(true);
  auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules | EShMsgReadHlsl |
                              EShMsgHlslOffsets | EShMsgHlslLegalization | EShMsgHlslDX9Compatible);
  r.parsed = shader.parse(GetDefaultResources(), 100, false, messages);
  r.shader_log = shader.getInfoLog();
  if (!r.parsed) return r;
  glslang::TProgram program;
  program.addShader(&shader);
  r.linked = program.link(messages) && program.mapIO();
  r.program_log = program.getInfoLog();
  if (!r.linked) return r;
  glslang::TIntermediate* ir = program.getIntermediate(lang);
  if (!ir) {
    r.build_log = "error: no code generated";
    return r;
  }
  spv::SpvBuildLogger logger;
  glslang::SpvOptions spv_options;
  spv_options.disableOptimizer = false;  // HLSL needs legalization passes
  spv_options.validate = false;
  spv_options.generateDebugInfo = debug_lines;
  glslang::GlslangToSpv(*ir, r.spirv, &logger, &spv_options);
  r.build_log = logger.getAllMessages();
  if (validate && r.build_log.find("error") == std::string::npos) {
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
    tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&,
                                 const char* m) { r.validation += std::string(m) + "\n"; });
    if (!tools.Validate(r.spirv) && r.validation.empty()) r.validation = "invalid module";
  }
  return r;
}

std::string check_glsl(const std::string& text, Stage stage) {
  init_glslang();
  EShLanguage lang = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(lang);
  const char* source = text.c_str();
  shader.setStrings(&source, 1);
  // The #version line decides the dialect; 100 is only the default for a text without one.
  if (shader.parse(GetDefaultResources(), 100, false, EShMsgDefault)) return "";
  std::string log = shader.getInfoLog();
  std::string first = log.substr(0, log.find('\n'));
  return first.rfind("ERROR: ", 0) == 0 ? first.substr(7) : first;
}

std::optional<std::vector<uint32_t>> finish_hlsl_compile(RawCompile raw, const StageSource& source,
                                                         SourceLoc fallback, Diagnostics& diags) {
  map_log(raw.shader_log, source, fallback, diags, false);
  if (!raw.parsed) {
    if (!diags.has_errors()) diags.error(fallback, "HLSL compilation failed");
    return std::nullopt;
  }
  if (!raw.linked) {
    map_log(raw.program_log, source, fallback, diags, false);
    if (!diags.has_errors()) {
      std::string why = raw.program_log;
      while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back()))) why.pop_back();
      diags.error(fallback, why.empty() ? "HLSL link failed (glslang gave no reason)"
                                        : "HLSL link failed: " + why);
    }
    return std::nullopt;
  }
  if (raw.build_log.find("error") != std::string::npos) {
    diags.error(fallback, "SPIR-V generation failed: " + raw.build_log);
    return std::nullopt;
  }
  if (!raw.validation.empty()) {
    diags.error(fallback,
                "glslang produced invalid SPIR-V for this shader (a glslang bug; the construct is "
                "not supported): " + raw.validation);
    return std::nullopt;
  }
  return std::move(raw.spirv);
}

std::optional<std::vector<uint32_t>> compile_hlsl_to_spirv(const StageSource& source, Stage stage,
                                                           bool validate, SourceLoc fallback,
                                                           Diagnostics& diags, bool debug_lines) {
  return finish_hlsl_compile(
      compile_hlsl_raw(source.text, source.entry, stage, validate, debug_lines), source, fallback,
      diags);
}

void warm_up_hlsl_compiler() {
  static std::once_flag once;
  std::call_once(once, [] {
    (void)compile_hlsl_raw("float4 fx9_entry(float4 p : POSITION) : SV_Position { return p; }\n",
                           "fx9_entry", Stage::Vertex, false);
    (void)compile_hlsl_raw("float4 fx9_entry() : SV_Target0 { return 1; }\n", "fx9_entry",
                           Stage::Pixel, false);
  });
}

}  // namespace fx
