// glslang in a long-lived child process: glslang crashes on some malformed HLSL, and a crash
// there must become a located error, not take the host down. The child is forked once (after
// glslang's built-in tables are built, so it inherits them), serves compiles over a socket, and
// is forked again after it dies.
#pragma once

#include <optional>
#include <string>

#include "spirv_backends.h"

namespace fx {

// nullopt when the compiler process died on this input; `why` then says how.
std::optional<RawCompile> compile_in_compiler_process(const std::string& text, const std::string& entry,
                                                      Stage stage, bool validate, std::string& why,
                                                      bool debug_lines = false);

}  // namespace fx
