// Arguments every subcommand shares (effect files, sizes, fxc's spellings).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "commands.h"

namespace fx9_tools {

void add_effect_args(CLI::App& cmd, EffectArgs& args) {
  cmd.add_option("effect", args.file, "effect file (.fx)")->required();
  cmd.add_option("-D,--define", args.defines, "define a macro: NAME or NAME=VALUE")->take_all();
  cmd.add_option("-I,--include", args.include_dirs, "add a directory for #include")->take_all();
  cmd.add_option("-t,--technique", args.technique, "only this technique");
  cmd.add_option("-p,--pass", args.pass, "only this pass (with or without -t)");
  add_standalone_args(cmd, args);
}

bool parse_size(const std::string& text, uint32_t& width, uint32_t& height, std::string& error) {
  unsigned w = 0, h = 0;
  char x = 0;
  std::istringstream ss(text);
  if (!(ss >> w >> x >> h) || (x != 'x' && x != 'X') || w == 0 || h == 0 || w > kMaxSide ||
      h > kMaxSide || !ss.eof()) {
    error = "--size takes WxH with sides of 1.." + std::to_string(kMaxSide) + ", got '" + text + "'";
    return false;
  }
  width = w;
  height = h;
  return true;
}

void add_standalone_args(CLI::App& cmd, EffectArgs& args) {
  cmd.add_option("--profile", args.profile,
                 "the file is a stand-alone shader: compile it with this profile (fxc /T)");
  cmd.add_option("--entry", args.entry, "the stand-alone shader's entry point (fxc /E; default main)");
}

std::vector<std::string> translate_fxc_arguments(int argc, char** argv) {
  static const std::pair<const char*, const char*> kFlags[] = {
      {"/T", "--profile"}, {"/E", "--entry"}, {"/D", "-D"}, {"/I", "-I"}};
  std::vector<std::string> out;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    std::string flag = a.substr(0, 2), rest = a.size() > 2 ? a.substr(2) : "";
    const char* ours = nullptr;
    for (const auto& [fxc, mapped] : kFlags)
      if (flag == fxc) ours = mapped;
    // A joined value (/Tps_3_0, /Emain, /DNAME=1) must not look like a path (/Data/x.fx):
    // no further '/', and no file of that name.
    std::error_code ec;
    bool joined_ok = !rest.empty() && flag != "/I" && rest.find('/') == std::string::npos &&
                     !std::filesystem::exists(a, ec);
    if (ours && (rest.empty() || joined_ok)) {
      out.push_back(ours);
      if (!rest.empty()) out.push_back(rest);
    } else {
      out.push_back(a);
    }
  }
  std::reverse(out.begin(), out.end());  // CLI11 parses a reversed vector
  return out;
}

int fail(const std::string& message) {
  std::cerr << "fx9: error: " << message << "\n";
  return 1;
}

std::string bundled_effects_dir() {
  std::error_code ec;
  if (std::filesystem::is_directory(FX9_EFFECTS_DIR, ec)) return FX9_EFFECTS_DIR;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return FX9_EFFECTS_DIR;
  // bin/fx9 is one level under the prefix, libexec/fx9/fx9-gl (the GL tools) two.
  for (std::filesystem::path prefix :
       {exe.parent_path().parent_path(), exe.parent_path().parent_path().parent_path()}) {
    std::filesystem::path installed = prefix / "share" / "fx9" / "effects";
    if (std::filesystem::is_directory(installed, ec)) return installed.string();
  }
  return FX9_EFFECTS_DIR;
}

int run_command_line(CLI::App& app, int argc, char** argv, const int& exit_code) {
  try {
    app.parse(translate_fxc_arguments(argc, argv));
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit_code;
}

}  // namespace fx9_tools
