// fx9's GL tools: the subcommands that draw (run, view and the thesis's pipeline), in their own
// executable because they load OpenGL, OpenImageIO, OpenCV, Assimp, cairo and GLFW. The fx9
// front end (main.cpp) starts it with the user's arguments; installed as libexec/fx9/fx9-gl.
#include <vector>

#include "commands.h"
#include "gl_tools.h"

int main(int argc, char** argv) {
  CLI::App app{fx9_tools::kToolDescription, "fx9"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fx9_tools::kToolVersion);
  int exit_code = 0;
  fx9_tools::register_run(app, exit_code);
  fx9_tools::register_calibrate(app, exit_code);
  fx9_tools::register_corners(app, exit_code);
  fx9_tools::register_preprocess(app, exit_code);
  fx9_tools::register_capture(app, exit_code);
  fx9_tools::register_stereo(app, exit_code);
  fx9_tools::register_synthesize(app, exit_code);
  fx9_tools::register_bench(app, exit_code);
#ifdef FX9_HAVE_VIEW
  fx9_tools::register_view(app, exit_code);
#endif
  return fx9_tools::run_command_line(app, argc, argv, exit_code);
}
