// OpenCV FileStorage YAML (what cv::FileStorage writes to .yml/.yaml: a "%YAML:1.0" line, then
// a mapping of scalars and !!opencv-matrix nodes), read through libyaml into the same entries
// as the XML form. Internal to hostmath: read_opencv_storage picks the reader by content.
#pragma once

#include <string>

#include "hostmath/calibration_io.h"

namespace hostmath {

// `text` is the file's content; errors are "path:line: error: message".
Result<StorageEntries> parse_opencv_yaml(const std::string& path, std::string text);

// OpenCV's one-channel element types ("d", "f", "i", "u", "s", "w", "c").
bool is_opencv_scalar_type(const std::string& dt);

}  // namespace hostmath
