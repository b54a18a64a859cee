// The fx9 front end (main.cpp) and the GL tools (gl_main.cpp, the fx9-gl executable): which
// subcommands draw, and how the front end runs them.
#pragma once

namespace fx9_tools {

inline constexpr const char* kToolDescription = "fx9: run Direct3D 9 effect files (.fx) on OpenGL";
inline constexpr const char* kToolVersion = "fx9 " FX9_VERSION;

// The subcommands of the GL tools, as fx9 --help lists them (the GL tools' own registrations say
// the same; tests/cli/no_gl_test.sh compares the two help texts).
struct GlCommand {
  const char* name;
  const char* description;
};
inline constexpr GlCommand kGlCommands[] = {
    {"run", "render a technique (or a chain of techniques) to an image"},
    {"calibrate",
     "stereo calibration from chessboard image pairs (LEFT RIGHT ...) or a corner file"},
    {"corners",
     "Harris corners of an image on the GPU (the thesis's pipeline): a list and a picture"},
    {"preprocess",
     "undistort + rectify a stereo pair or two sequences on the GPU, with a picture that proves "
     "it"},
    {"capture",
     "grab two cameras (or video files), pair their frames by timestamp and rectify each pair "
     "on the GPU as fx9 preprocess does, with a sync report"},
    {"stereo", "dense disparity of a rectified stereo pair on the GPU"},
    {"synthesize", "a view between the two cameras of a rectified pair, on the GPU"},
    {"bench",
     "the thesis's measurement: preprocessing stand-alone and in front of stereo matching + view "
     "synthesis"},
#ifdef FX9_HAVE_VIEW
    {"view", "show an effect in a window: mesh, orbit camera, parameter panel, reload on save"},
#endif
};

// The entry of kGlCommands named `name`, or null.
const GlCommand* find_gl_command(const char* name);

// Runs the GL tools (fx9-gl beside this executable in a build tree, libexec/fx9/fx9-gl when
// installed) with these arguments, passes signals on to it and returns its exit status. A
// missing fx9-gl, or one that cannot start because a library it needs is not installed, is an
// error that says so (exit 1).
int run_gl_tools(int argc, char** argv);

}  // namespace fx9_tools
