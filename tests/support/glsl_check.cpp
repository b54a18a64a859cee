#include "glsl_check.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <memory>
#include <mutex>

namespace fx9_test {

std::string check_glsl_program(const std::string& vertex, const std::string& fragment) {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
  auto messages = EShMessages(EShMsgDefault);
  std::string log;
  glslang::TProgram program;
  std::unique_ptr<glslang::TShader> shaders[2];
  const std::string* sources[2] = {&vertex, &fragment};
  EShLanguage stages[2] = {EShLangVertex, EShLangFragment};
  for (int i = 0; i < 2; ++i) {
    shaders[i] = std::make_unique<glslang::TShader>(stages[i]);
    const char* text = sources[i]->c_str();
    shaders[i]->setStrings(&text, 1);
    shaders[i]->setEnvInput(glslang::EShSourceGlsl, stages[i], glslang::EShClientOpenGL, 450);
    shaders[i]->setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    shaders[i]->setEnvTarget(glslang::EShTargetNone, glslang::EShTargetLanguageVersion(0));
    if (!shaders[i]->parse(GetDefaultResources(), 450, ECoreProfile, false, false, messages))
      log += std::string(i ? "fragment" : "vertex") + ": " + shaders[i]->getInfoLog();
    program.addShader(shaders[i].get());
  }
  if (!log.empty()) return log;
  if (!program.link(messages)) return std::string("link: ") + program.getInfoLog();
  return "";
}

}  // namespace fx9_test
