// Fuzzes everything that reads untrusted effect text. Includes resolve only to the few headers
// the seed corpus uses, held in memory, so runs never touch the disk.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "fx/effect_compiler.h"

namespace {

const std::map<std::string, std::string>& headers() {
  static const std::map<std::string, std::string> h = [] {
    std::map<std::string, std::string> m;
    for (const char* rel : {"effects/common.fxh", "effects/undistort.fx",
                            "tests/fx/errors/common.fxh", "tests/fx/golden/features.fxh"}) {
      std::string path = std::string(FX9_SOURCE_DIR) + "/" + rel;
      if (auto text = fx::read_text_file(path))
        m[std::filesystem::path(rel).filename().string()] = *text;
    }
    return m;
  }();
  return h;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  fx::CompileOptions options;
  options.translate.use_cache = false;  // every input reaches glslang
  options.preprocess.max_include_depth = 8;
  options.preprocess.read_file = [](const std::string& path) -> std::optional<std::string> {
    auto it = headers().find(std::filesystem::path(path).filename().string());
    if (it == headers().end()) return std::nullopt;
    return it->second;
  };
  auto result = fx::compile_effect_source(
      "fuzz.fx", std::string(reinterpret_cast<const char*>(data), size), options);
  // Formatting walks every location: it must stay in bounds.
  std::string text = result->format_diagnostics();
  (void)text;
  if (result->effect) (void)fx::dump_ast(*result->effect);
  return 0;
}
