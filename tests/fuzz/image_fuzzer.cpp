// Fuzzes the image readers (PNG, JPEG, PGM/PPM, PFM): what fx9 run, fx9 corners and fx9
// calibrate read from the user. The first byte picks the format (the readers dispatch on the
// file's extension), the rest is the file, written to a temporary path per process.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "runtime/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 256 * 1024) return 0;
  static const char* kExtensions[] = {".png", ".jpg", ".pgm", ".ppm", ".pfm"};
  static const std::string base =
      (std::filesystem::temp_directory_path() / ("fx9_image_fuzz_" + std::to_string(::getpid())))
          .string();
  std::string path = base + kExtensions[data[0] % 5];
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  }
  rt::Image image;
  std::string error = rt::read_image(path, image);
  // A successful read must describe a consistent image.
  if (error.empty() && image.data.size() != size_t(image.width) * image.height * image.channels)
    __builtin_trap();
  std::remove(path.c_str());
  return 0;
}
