// The effect preprocessor, as fxc runs it: #include (quoted: relative to the including file, then
// the include dirs; angled: the include dirs), #define with object-like and function-like macros
// (# and ##), #undef, #if/#ifdef/#ifndef/#elif/#else/#endif, #error, #warning, #pragma once.
// Other #pragma lines pass through as Pragma tokens, so pack_matrix reaches the HLSL compiler.
//
// The output is a token stream in which every token keeps the location the user wrote it at
// (tokens produced by a macro carry the location of the macro's use), so every later diagnostic
// points into the user's own file, through any number of #includes.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fx/diagnostics.h"
#include "fx/token.h"

namespace fx {

struct PreprocessOptions {
  std::vector<std::string> include_dirs;
  std::vector<std::pair<std::string, std::string>> defines;  // NAME -> VALUE ("1" when empty)
  // Reads an included file; the default reads from disk. Lets effects be created from memory.
  std::function<std::optional<std::string>(const std::string& path)> read_file;
  unsigned max_include_depth = 64;
};

std::vector<Token> preprocess(SourceManager& sources, uint32_t main_file,
                              const PreprocessOptions& options, Diagnostics& diags);

// Reads a whole file; nullopt when it cannot be read.
std::optional<std::string> read_text_file(const std::string& path);

// "NAME=VALUE" or "NAME" as given on a command line.
std::pair<std::string, std::string> parse_define(const std::string& text);

}  // namespace fx
