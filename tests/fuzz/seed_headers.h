// The few headers the fuzzers' seed corpus includes, read once and held in memory, so that a
// fuzz run resolves #include without touching the disk (by file name, wherever it was asked for).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "fx/effect_compiler.h"

namespace fx9_fuzz {

inline const std::map<std::string, std::string>& seed_headers() {
  static const std::map<std::string, std::string> h = [] {
    std::map<std::string, std::string> m;
    for (const char* rel : {"effects/common.fxh", "effects/undistort.fx", "tests/fx/errors/common.fxh",
                            "tests/fx/golden/features.fxh"}) {
      std::string path = std::string(FX9_SOURCE_DIR) + "/" + rel;
      if (auto text = fx::read_text_file(path)) m[std::filesystem::path(rel).filename().string()] = *text;
    }
    return m;
  }();
  return h;
}

// The seed header called `path`'s file name, or nullopt.
inline std::optional<std::string> seed_header(const std::string& path) {
  auto it = seed_headers().find(std::filesystem::path(path).filename().string());
  if (it == seed_headers().end()) return std::nullopt;
  return it->second;
}

}  // namespace fx9_fuzz
