#include "atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace hostmath::detail {

std::string write_file_atomically(const std::string& path, const std::string& content) {
  std::string tmp = path + ".tmp" + std::to_string(getpid());
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    out.close();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return path + ": error: cannot write the file";
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return path + ": error: cannot write the file";
  }
  return "";
}

}  // namespace hostmath::detail
