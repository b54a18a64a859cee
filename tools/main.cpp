// The fx9 command line's front end. The compiler commands (translate, check, disasm) run here,
// in a process that links only the effect compiler: no GL, OpenCV, OpenImageIO, Assimp, cairo or
// GLFW is loaded, so fx9 --version takes milliseconds and fx9 check runs where no GL is
// installed. The commands that draw run in the GL tools' executable (gl_main.cpp), started with
// the same arguments (gl_tools.cpp).
#include <vector>

#include "commands.h"
#include "gl_tools.h"

int main(int argc, char** argv) {
  if (argc > 1 && fx9_tools::find_gl_command(argv[1])) return fx9_tools::run_gl_tools(argc, argv);
  CLI::App app{fx9_tools::kToolDescription, "fx9"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fx9_tools::kToolVersion);
  int exit_code = 0;
  fx9_tools::register_translate(app, exit_code);
  fx9_tools::register_check(app, exit_code);
  fx9_tools::register_disasm(app, exit_code);
  // Named here for fx9 --help; their options are the GL tools' own (fx9 run --help).
  for (const fx9_tools::GlCommand& c : fx9_tools::kGlCommands)
    app.add_subcommand(c.name, c.description);
  return fx9_tools::run_command_line(app, argc, argv, exit_code);
}
