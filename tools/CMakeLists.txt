# The fx9 command line, in two executables. fx9 (main.cpp) is the front end: the compiler
# commands (fx9_compiler_commands: translate, check, disasm) on fx alone, so it starts in
# milliseconds and runs where no GL is installed. fx9-gl (gl_main.cpp) has every command that
# draws (fx9_commands, on runtime, scene and vision: OpenGL, OpenImageIO, Assimp, cairo, GLFW);
# the front end starts it for those (gl_tools.cpp). Tests link the libraries to reach the pieces
# (e.g. the frame lists). The thesis's pipeline the commands drive is fx9::vision (vision/); what
# is here parses options, reads and writes files and prints.
add_library(fx9_compiler_commands STATIC arguments.cpp translate_command.cpp disasm_command.cpp)
target_include_directories(fx9_compiler_commands PUBLIC .)
target_link_libraries(fx9_compiler_commands PUBLIC fx fx9_base CLI11::CLI11 PRIVATE fx9_warnings)
# fx9 corners and fx9 preprocess run the bundled effects (--effects overrides the folder); fx9
# preprocess with no arguments runs on the bundled pairs in data/.
target_compile_definitions(fx9_compiler_commands PUBLIC
  FX9_EFFECTS_DIR="${PROJECT_SOURCE_DIR}/effects" FX9_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_library(fx9_commands STATIC
  run_command.cpp calibrate_command.cpp corners_command.cpp
  preprocess_command.cpp rectify_mode_args.cpp frame_sequence.cpp stereo_command.cpp
  bench_command.cpp bench_plot.cpp frame_timing.cpp scene_args.cpp)
target_include_directories(fx9_commands PUBLIC .)
target_link_libraries(fx9_commands PUBLIC fx9_compiler_commands fx runtime hostmath scene vision
  fx9_base CLI11::CLI11 PRIVATE fx9_warnings)
# fx9 capture: two cameras or videos (fx9::capture) paired and rectified.
target_sources(fx9_commands PRIVATE capture_command.cpp)
target_link_libraries(fx9_commands PRIVATE capture)

# fx9 view: a GLFW window with a Dear ImGui panel. Debian's libimgui-dev ships the core as a
# library and the GLFW and OpenGL 3 backends as sources; they build here without fx9's warning
# flags (they are not fx9's code).
find_package(glfw3 3.3 CONFIG QUIET)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
set(FX9_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
  "folder holding imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp")
if(glfw3_FOUND AND IMGUI_FOUND AND EXISTS ${FX9_IMGUI_BACKENDS}/imgui_impl_glfw.cpp)
  add_library(fx9_imgui_backends STATIC ${FX9_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
    ${FX9_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
  target_include_directories(fx9_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
  target_compile_options(fx9_imgui_backends PRIVATE -w)
  target_link_libraries(fx9_imgui_backends PUBLIC PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
  target_sources(fx9_commands PRIVATE view_command.cpp)
  target_link_libraries(fx9_commands PRIVATE fx9_imgui_backends)
  target_compile_definitions(fx9_commands PUBLIC FX9_HAVE_VIEW=1)
  set(FX9_VIEW ON)
  message(STATUS "fx9: GLFW and Dear ImGui found: building fx9 view")
else()
  message(STATUS "fx9: GLFW or Dear ImGui (libglfw3-dev, libimgui-dev) missing: no fx9 view")
endif()

# fx9 bench compares with OpenCV's CPU remap (vision_opencv, built where OpenCV is installed).
option(FX9_BENCH_OPENCV "compare fx9 bench with OpenCV's CPU remap when OpenCV is found" ON)
if(TARGET vision_opencv AND FX9_BENCH_OPENCV)
  target_link_libraries(fx9_commands PRIVATE vision_opencv)
  target_compile_definitions(fx9_commands PRIVATE FX9_HAVE_OPENCV=1)
  message(STATUS "fx9: fx9 bench compares with OpenCV's CPU remap")
endif()

# The front end finds fx9-gl beside itself (a build tree) or in libexec/fx9 (installed: the path
# from bin/ is fixed here); building fx9 builds both.
file(RELATIVE_PATH FX9_GL_TOOLS_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
  ${CMAKE_INSTALL_FULL_LIBEXECDIR}/fx9)
add_executable(fx9-gl gl_main.cpp)
target_link_libraries(fx9-gl PRIVATE fx9_commands fx9_warnings)
add_executable(fx9 main.cpp gl_tools.cpp)
target_link_libraries(fx9 PRIVATE fx9_compiler_commands fx9_warnings)
target_compile_definitions(fx9 PRIVATE FX9_GL_TOOLS_FROM_BINDIR="${FX9_GL_TOOLS_FROM_BINDIR}")
foreach(exe fx9 fx9-gl)
  target_compile_definitions(${exe} PRIVATE FX9_VERSION="${PROJECT_VERSION}")
endforeach()
if(FX9_VIEW)
  target_compile_definitions(fx9 PRIVATE FX9_HAVE_VIEW=1)
endif()
add_dependencies(fx9 fx9-gl)

# man fx9: generated from the tool's own --help by help2man (cmake/man_page.cmake), each
# subcommand's help a section; installed with the tool (cmake/install.cmake).
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/fx9.1
    COMMAND ${CMAKE_COMMAND} -DFX9=$<TARGET_FILE:fx9> -DHELP2MAN=${HELP2MAN}
            -DOUT=${CMAKE_BINARY_DIR}/fx9.1 -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    DEPENDS fx9 fx9-gl ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake VERBATIM)
  add_custom_target(fx9_man ALL DEPENDS ${CMAKE_BINARY_DIR}/fx9.1)
endif()
