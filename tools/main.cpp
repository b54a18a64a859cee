#include <iostream>

#include "commands.h"

namespace fx9_tools {

void add_effect_args(CLI::App& cmd, EffectArgs& args) {
  cmd.add_option("effect", args.file, "effect file (.fx)")->required();
  cmd.add_option("-D,--define", args.defines, "define a macro: NAME or NAME=VALUE")->take_all();
  cmd.add_option("-I,--include", args.include_dirs, "add a directory for #include")->take_all();
  cmd.add_option("-t,--technique", args.technique, "only this technique");
  cmd.add_option("-p,--pass", args.pass, "only this pass (with or without -t)");
}

}  // namespace fx9_tools

int main(int argc, char** argv) {
  CLI::App app{"fx9: run Direct3D 9 effect files (.fx) on OpenGL"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "fx9 0.1.0");
  int exit_code = 0;
  fx9_tools::register_translate(app, exit_code);
  fx9_tools::register_check(app, exit_code);
  fx9_tools::register_run(app, exit_code);
  fx9_tools::register_calibrate(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return exit_code;
}
