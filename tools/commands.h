// The fx9 command line, one file per subcommand.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fx9_tools {

// Options shared by every subcommand that loads an effect, named as fxc and glslangValidator
// name them (-D, -I, -T-like technique selection by name).
struct EffectArgs {
  std::string file;
  std::vector<std::string> defines;
  std::vector<std::string> include_dirs;
  std::string technique;
  std::string pass;
  std::string profile, entry;  // a stand-alone shader file: compile `entry` with `profile`
};

// Adds --profile/--entry (fxc's /T and /E) to a subcommand.
void add_standalone_args(CLI::App& cmd, EffectArgs& args);

// fxc's spellings (/T ps_3_0, /E main, /D X=1, /I dir, also /Tps_3_0) as fx9's options.
std::vector<std::string> translate_fxc_arguments(int argc, char** argv);

// Parses the command line (fxc's spellings translated), which runs the chosen command's callback:
// `exit_code` as the command set it, 0 for --help, 2 for a bad option (CLI11 says which).
int run_command_line(CLI::App& app, int argc, char** argv, const int& exit_code);

void add_effect_args(CLI::App& cmd, EffectArgs& args);

// "fx9: error: MESSAGE" on stderr; returns 1, the exit code of a run that failed on its input.
int fail(const std::string& message);

// The picture an effect's 2D textures show when nothing names a file for them (the bundled
// Aloe image where the source tree is there, else "" for the placeholder checker).
std::string default_image();

// The thesis effects: the source tree's effects/ when it is there (a build), else
// share/fx9/effects beside the installed binary (cmake --install, the .deb).
std::string bundled_effects_dir();

// --size WxH: sides of 1..kMaxSide; false (and `error` says why) otherwise.
constexpr unsigned kMaxSide = 16384;
bool parse_size(const std::string& text, uint32_t& width, uint32_t& height, std::string& error);

// Each returns the process exit code: 0 success, 1 the effect has errors, 2 bad usage or I/O.
void register_translate(CLI::App& app, int& exit_code);
void register_check(CLI::App& app, int& exit_code);
void register_run(CLI::App& app, int& exit_code);
void register_calibrate(CLI::App& app, int& exit_code);
void register_corners(CLI::App& app, int& exit_code);
void register_preprocess(CLI::App& app, int& exit_code);
void register_capture(CLI::App& app, int& exit_code);
void register_stereo(CLI::App& app, int& exit_code);
void register_synthesize(CLI::App& app, int& exit_code);
void register_bench(CLI::App& app, int& exit_code);
void register_disasm(CLI::App& app, int& exit_code);
void register_view(CLI::App& app, int& exit_code);  // where built with GLFW and ImGui

}  // namespace fx9_tools
