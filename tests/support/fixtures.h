// Helpers for tests that read files from the source tree and compare against golden files.
#pragma once

#include <string>
#include <vector>

namespace fx9_test {

std::string source_path(const std::string& relative);  // FX9_SOURCE_DIR/relative
std::string read_file(const std::string& path);        // "" when missing
void write_file(const std::string& path, const std::string& data);
std::vector<std::string> list_files(const std::string& dir, const std::string& extension);
// A file path as a test name: its stem with every non-alphanumeric character as '_'.
std::string file_test_name(const std::string& path);
// FX9_REGENERATE=1 in the environment: golden tests rewrite their expected files.
bool regenerate_goldens();

}  // namespace fx9_test
