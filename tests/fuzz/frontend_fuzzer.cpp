// Fuzzes fx9's front end up to the HLSL glslang would compile, and no further
// (TranslateOptions::hlsl_only): decoding, lexer, preprocessor, parser, D3D10 lowering, the
// assembly reader and HLSL writer, validation, the fixed-function generator and the HLSL
// emitter of every pass. Without glslang (and its compiler process) a run makes about ten
// times fx_fuzzer's executions a second from the same seeds.
//
// The input is the file "fuzz.fx" as compile_effect_file reads it, so it may also be an
// assembly shader (a version line first) or a compiled binary (by its magic). Includes resolve
// to the few headers the seed corpus uses, held in memory: runs never touch the disk.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fx/effect_compiler.h"
#include "seed_headers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string input(reinterpret_cast<const char*>(data), size);
  fx::CompileOptions options;
  options.translate.use_cache = false;
  options.translate.hlsl_only = true;  // stop before glslang
  options.preprocess.max_include_depth = 8;
  options.preprocess.read_file = [&input](const std::string& path) -> std::optional<std::string> {
    std::string name = std::filesystem::path(path).filename().string();
    if (name == "fuzz.fx") return input;
    return fx9_fuzz::seed_header(path);
  };
  auto result = fx::compile_effect_file("fuzz.fx", options);
  // Formatting walks every location: it must stay in bounds. Caret lines (which read the
  // source line back) for the first few only: a mangled input can have thousands of errors on
  // one long line, and printing each with its line was most of a run's time.
  size_t n = 0;
  for (const fx::Diagnostic& d : result->diagnostics.list())
    (void)fx::Diagnostics::format_one(d, &result->sources, n++ < 8);
  if (result->effect) (void)fx::dump_ast(*result->effect);
  return 0;
}
