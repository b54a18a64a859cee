// Fuzzes everything that reads untrusted effect text. Includes resolve only to the few headers
// the seed corpus uses, held in memory, so runs never touch the disk.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fx/effect_compiler.h"
#include "seed_headers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  fx::CompileOptions options;
  options.translate.use_cache = false;  // every input reaches glslang
  options.preprocess.max_include_depth = 8;
  options.preprocess.read_file = fx9_fuzz::seed_header;
  auto result = fx::compile_effect_source(
      "fuzz.fx", std::string(reinterpret_cast<const char*>(data), size), options);
  // Formatting walks every location: it must stay in bounds.
  std::string text = result->format_diagnostics();
  (void)text;
  if (result->effect) (void)fx::dump_ast(*result->effect);
  return 0;
}
