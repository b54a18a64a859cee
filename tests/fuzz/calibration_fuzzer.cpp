// Fuzzes the calibration readers fx9 preprocess and fx9 calibrate take from the user: OpenCV
// FileStorage XML and YAML (the whole stereo calibration on top) and fx9's corner files. The
// first byte picks the reader, the rest is the file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "hostmath/calibration_io.h"
#include "hostmath/corner_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 64 * 1024) return 0;
  std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  if (data[0] % 3 == 2) {
    auto corners = hostmath::parse_corner_file(text, "fuzz.txt");
    // A file that parses describes consistent views.
    if (corners.ok() && (corners->first.size() != corners->second.size())) __builtin_trap();
    return 0;
  }
  static const std::string base = (std::filesystem::temp_directory_path() /
                                   ("fx9_calibration_fuzz_" + std::to_string(::getpid())))
                                      .string();
  std::string path = base + (data[0] % 3 == 0 ? ".xml" : ".yml");
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  auto entries = hostmath::read_opencv_storage(path);
  if (entries.ok()) {
    for (const auto& [name, m] : *entries)
      if (m.size() == 0) __builtin_trap();  // every entry holds values
    (void)hostmath::read_stereo_calibration(path);
    (void)hostmath::read_camera_intrinsics(path);
  }
  std::remove(path.c_str());
  return 0;
}
