// Writing a whole file so that a failure never leaves a half-written one behind: the content goes
// to a temporary name beside the target, then a rename replaces the target.
#pragma once

#include <string>

namespace fx9 {

// Returns false (errno set) when the file cannot be written; the target is then untouched.
bool write_file_atomically(const std::string& path, const std::string& content);

}  // namespace fx9
