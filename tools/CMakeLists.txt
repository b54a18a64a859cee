# The fx9 command line: every subcommand in fx9_commands (so tests reach the pieces, e.g. the
# stereo rectifier and the frame lists), main.cpp on top.
# Pictures (corner overlays, rectification proofs) are drawn with cairo.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(fx9_commands STATIC
  arguments.cpp translate_command.cpp run_command.cpp calibrate_command.cpp corners_command.cpp harris_detector.cpp
  preprocess_command.cpp canvas.cpp frame_sequence.cpp stereo_rectifier.cpp stereo_setup.cpp
  rectification_proof.cpp stereo_matcher.cpp stereo_command.cpp view_synthesizer.cpp
  bench_command.cpp frame_timing.cpp)
target_include_directories(fx9_commands PUBLIC .)
target_link_libraries(fx9_commands PUBLIC fx runtime hostmath fx9_base CLI11::CLI11 PkgConfig::CAIRO
  PRIVATE fx9_warnings)
# fx9 corners and fx9 preprocess run the bundled effects (--effects overrides the folder); fx9
# preprocess with no arguments runs on the bundled pairs in data/.
target_compile_definitions(fx9_commands PUBLIC FX9_EFFECTS_DIR="${PROJECT_SOURCE_DIR}/effects"
  FX9_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(fx9 main.cpp)
target_link_libraries(fx9 PRIVATE fx9_commands fx9_warnings)
