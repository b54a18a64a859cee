// --fused, --two-pass and --map: the rectifier's three ways, as fx9 preprocess and fx9 capture
// take them.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "vision/stereo_rectifier.h"

namespace fx9_tools {

struct RectifyModeArgs {
  bool fused = false, two_pass = false, map = false;
};

void add_rectify_mode_args(CLI::App& cmd, RectifyModeArgs& args);

// The mode the flags pick (fused when none is given); "" or why not (more than one given).
std::string rectify_mode(const RectifyModeArgs& args, vision::RectifyMode& mode);

}  // namespace fx9_tools
