// Writes through a temporary file and a rename, so a failure never leaves a half-written file.
#pragma once

#include <string>

namespace hostmath::detail {

// Returns "" or "path: error: cannot write the file".
std::string write_file_atomically(const std::string& path, const std::string& content);

}  // namespace hostmath::detail
