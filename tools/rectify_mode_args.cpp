#include "rectify_mode_args.h"

namespace fx9_tools {

void add_rectify_mode_args(CLI::App& cmd, RectifyModeArgs& args) {
  cmd.add_flag("--fused", args.fused, "one pass: homography + lens model (the default)");
  cmd.add_flag("--two-pass", args.two_pass,
               "distortion correction, then rectification (the thesis's order)");
  cmd.add_flag("--map", args.map, "a precomputed backward map texture");
}

std::string rectify_mode(const RectifyModeArgs& args, vision::RectifyMode& mode) {
  if (int(args.fused) + int(args.two_pass) + int(args.map) > 1)
    return "--fused, --two-pass and --map exclude each other";
  mode = args.two_pass ? vision::RectifyMode::TwoPass
         : args.map    ? vision::RectifyMode::Map
                       : vision::RectifyMode::Fused;
  return "";
}

}  // namespace fx9_tools
