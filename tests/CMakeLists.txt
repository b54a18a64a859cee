include(GoogleTest)

# Test helpers: a GLSL compile check through glslang's GLSL front end (no GL context needed).
add_library(fx9_test_support STATIC support/glsl_check.cpp support/fixtures.cpp)
target_include_directories(fx9_test_support PUBLIC support)
target_compile_definitions(fx9_test_support PRIVATE ENABLE_HLSL)
target_compile_definitions(fx9_test_support PUBLIC
  FX9_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fx9_test_support
  PUBLIC fx GTest::gtest
  PRIVATE fx9_warnings glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)

add_executable(fx_tests
  fx/lexer_test.cpp
  fx/preprocessor_test.cpp
  fx/parser_test.cpp
  fx/states_test.cpp
  fx/validate_test.cpp
  fx/translator_test.cpp
  fx/golden_test.cpp
  fx/error_fixtures_test.cpp
  fx/compat_test.cpp
  fx/targets_test.cpp
  fx/asm_test.cpp
  fx/asm_golden_test.cpp
  fx/bytecode_test.cpp)
target_link_libraries(fx_tests PRIVATE fx fx9_test_support fx9_warnings GTest::gtest_main)
# bytecode_test.cpp checks the decoder's instruction list itself (fx/src/bytecode/).
target_include_directories(fx_tests PRIVATE ${PROJECT_SOURCE_DIR}/fx/src)
gtest_discover_tests(fx_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fx)

# The command line, end to end: exit codes, located errors, no output file on failure.
add_test(NAME cli_tests
  COMMAND ${CMAKE_COMMAND} -E env FX9=$<TARGET_FILE:fx9> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_tests PROPERTIES LABELS cli)
# fx9 capture on two videos made by gst-launch-1.0 from the bundled pairs, and live test sources.
add_test(NAME capture_cli_tests
  COMMAND ${CMAKE_COMMAND} -E env FX9=$<TARGET_FILE:fx9> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/capture_test.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(capture_cli_tests PROPERTIES LABELS cli ENVIRONMENT "LP_NUM_THREADS=2")

# The compiler with no GL installed: fx9 check / translate / disasm work and fx9 run says what is
# missing, with the GL libraries hidden from the dynamic loader by an rtld-audit library (built
# without sanitizers: it runs inside the loader); readelf and ldd check what fx9 links.
add_library(fx9_hide_libraries MODULE cli/hide_libraries.c)
target_compile_options(fx9_hide_libraries PRIVATE -fno-sanitize=all)
target_link_options(fx9_hide_libraries PRIVATE -fno-sanitize=all)
add_test(NAME no_gl_tests
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/no_gl_test.sh $<TARGET_FILE:fx9> $<TARGET_FILE:fx9-gl>
          $<TARGET_FILE:fx9_hide_libraries> $<TARGET_FILE:fx> $<TARGET_FILE:runtime>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(no_gl_tests PROPERTIES LABELS cli ENVIRONMENT "LP_NUM_THREADS=2")

# The installed tree as a user meets it: cmake --install, a find_package(fx9) consumer
# (examples/headless), the same through pkg-config, the installed tool. Not in sanitizer builds:
# their static libraries need the consumer to link the sanitizer runtimes too.
if(NOT FX9_SANITIZE AND NOT FX9_FUZZ)
  add_test(NAME install_tests
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_tests PROPERTIES LABELS install ENVIRONMENT "LP_NUM_THREADS=2")
endif()

# The API reference builds, and carries the headers' comments (through the input filter).
if(TARGET fx9_docs)
  add_test(NAME docs_tests COMMAND bash -c "'${CMAKE_COMMAND}' --build '${CMAKE_BINARY_DIR}' --target fx9_docs >/dev/null 2>&1 && test -f '${CMAKE_BINARY_DIR}/docs/html/classrt_1_1Effect.html' && grep -q 'current on the calling thread' '${CMAKE_BINARY_DIR}/docs/html/namespacert.html'")
  set_tests_properties(docs_tests PROPERTIES LABELS docs)
endif()

# examples/window in a real (Xvfb) window, where GLFW and Xvfb are installed.
find_program(XVFB_RUN xvfb-run)
# Not in sanitizer builds: Mesa's GLX and X11 keep allocations LeakSanitizer reports.
if(TARGET window_example AND XVFB_RUN AND NOT FX9_SANITIZE AND NOT FX9_FUZZ)
  add_test(NAME window_example_tests
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/window_test.sh $<TARGET_FILE:window_example>
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(window_example_tests PROPERTIES LABELS example
    ENVIRONMENT "LP_NUM_THREADS=2")
endif()

# fx9 view in a real (Xvfb) window: its screenshot equals fx9 run's picture, edits reload, a
# broken edit keeps the last good version. Where fx9 view is built (GLFW and Dear ImGui).
if(TARGET fx9_imgui_backends AND XVFB_RUN AND NOT FX9_SANITIZE AND NOT FX9_FUZZ)
  add_executable(view_tests tools/view_test.cpp)
  target_link_libraries(view_tests PRIVATE fx9_image fx9_warnings GTest::gtest_main)
  target_compile_definitions(view_tests PRIVATE FX9_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FX9_TOOL="$<TARGET_FILE:fx9>")
  add_dependencies(view_tests fx9)
  gtest_discover_tests(view_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tools RUN_SERIAL TRUE
    ENVIRONMENT "LP_NUM_THREADS=2")
endif()

# Runtime tests render through OSMesa and EGL (llvmpipe on CI) and compare with CPU references.
add_library(fx9_render_support STATIC support/render_fixture.cpp)
target_include_directories(fx9_render_support PUBLIC support)
target_link_libraries(fx9_render_support PUBLIC runtime GTest::gtest PRIVATE fx9_warnings)
target_compile_definitions(fx9_render_support PRIVATE FX9_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(runtime_tests
  runtime/conventions_test.cpp
  runtime/states_test.cpp
  runtime/sampling_test.cpp
  runtime/parameters_test.cpp
  runtime/formats_test.cpp
  runtime/thesis_effects_test.cpp
  runtime/memory_test.cpp
  runtime/compat_test.cpp
  runtime/shader_test.cpp
  runtime/asm_test.cpp
  runtime/fixed_function_test.cpp
  runtime/binary_test.cpp
  runtime/driver_fidelity_test.cpp
  runtime/driver_fidelity_stages_test.cpp
  runtime/indexed_draw_test.cpp
  runtime/bayer_test.cpp)
target_link_libraries(runtime_tests PRIVATE runtime fx9_render_support fx9_test_support fx9_warnings GTest::gtest_main)
# The embedding test creates its own OSMesa context, as an application would its window's.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA_FOR_TESTS REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL_FOR_TESTS REQUIRED IMPORTED_TARGET egl)
target_sources(runtime_tests PRIVATE runtime/embedding_test.cpp)
target_link_libraries(runtime_tests PRIVATE PkgConfig::OSMESA_FOR_TESTS PkgConfig::EGL_FOR_TESTS)
# Texture files: DDS built byte by byte, TGA/HDR by hand, EXR written through OpenImageIO.
find_package(OpenImageIO CONFIG REQUIRED)
target_sources(runtime_tests PRIVATE runtime/texture_file_test.cpp)
target_link_libraries(runtime_tests PRIVATE OpenImageIO::OpenImageIO)
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runtime
  ENVIRONMENT "LP_NUM_THREADS=2;FX9_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output")

# base/: the helpers under every layer.
add_executable(base_tests base/isolated_process_test.cpp)
target_link_libraries(base_tests PRIVATE fx9_base fx9_warnings GTest::gtest_main)
gtest_discover_tests(base_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS base)

# scene/: what effects need around them (scripts, ...), rendered on both devices.
add_executable(scene_tests scene/script_test.cpp)
target_link_libraries(scene_tests PRIVATE scene fx9_render_support fx9_warnings GTest::gtest_main)
# Standard semantics and annotations bound, textures named by annotations, procedural textures.
target_sources(scene_tests PRIVATE scene/sas_test.cpp scene/resources_test.cpp)
# Meshes: the built-in shapes' geometry, .x (text and binary) and .obj files, drawn on both devices.
target_sources(scene_tests PRIVATE scene/mesh_test.cpp scene/mesh_render_test.cpp)
# scene::EffectScene: the fixtures of each host's style drawn with nothing but their files.
target_sources(scene_tests PRIVATE scene/effect_scene_test.cpp)
target_compile_definitions(scene_tests PRIVATE FX9_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scene
  ENVIRONMENT "LP_NUM_THREADS=2;FX9_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output")

# capture/: timestamp pairing on synthetic streams, the threaded capture with in-memory sources,
# GStreamer sources on videos made at test time, the error paths of devices not present.
add_executable(capture_tests capture/pairing_test.cpp capture/sources_test.cpp
  capture/frame_image_test.cpp)
target_link_libraries(capture_tests PRIVATE capture fx9_warnings GTest::gtest_main)
target_compile_definitions(capture_tests PRIVATE FX9_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(capture_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS capture
  ENVIRONMENT "LP_NUM_THREADS=2")

# hostmath without GL: synthetic scenes and the real chessboard pairs (images read through the
# GL-free fx9_image). OpenCV, where installed, is a test-only oracle.
add_library(fx9_stereo_data STATIC support/stereo_data.cpp)
target_include_directories(fx9_stereo_data PUBLIC support)
target_compile_definitions(fx9_stereo_data PUBLIC FX9_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fx9_stereo_data PUBLIC hostmath GTest::gtest PRIVATE fx9_image fx9_warnings)

add_executable(hostmath_tests
  hostmath/d3dx_test.cpp
  hostmath/camera_test.cpp
  hostmath/epipolar_test.cpp
  hostmath/chessboard_test.cpp
  hostmath/stereo_data_test.cpp
  hostmath/calibration_io_test.cpp)
target_link_libraries(hostmath_tests PRIVATE hostmath fx9_stereo_data fx9_warnings GTest::gtest_main)
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs calib3d)
if(OpenCV_FOUND)
  target_sources(hostmath_tests PRIVATE hostmath/opencv_oracle_test.cpp)
  target_include_directories(hostmath_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(hostmath_tests PRIVATE ${OpenCV_LIBS})
  message(STATUS "fx9: OpenCV ${OpenCV_VERSION} found: hostmath tests compare against it")
else()
  message(STATUS "fx9: OpenCV not found: hostmath's OpenCV comparisons are not built")
endif()
gtest_discover_tests(hostmath_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS hostmath)

# fx9::vision, the thesis's pipeline: pictures without GL, the stereo rectifier (three ways, the
# hand-written GL yardstick, the copy floor) on the real chessboard pairs, matching and view
# synthesis on the Middlebury pairs, through OSMesa; OpenCV, where installed, as the oracle.
add_executable(vision_tests vision/rectifier_test.cpp vision/stereo_test.cpp)
target_link_libraries(vision_tests PRIVATE vision fx9_stereo_data fx9_render_support fx9_warnings
  GTest::gtest_main)
target_compile_definitions(vision_tests PRIVATE FX9_EFFECTS_DIR="${PROJECT_SOURCE_DIR}/effects")
if(TARGET vision_opencv)
  target_sources(vision_tests PRIVATE vision/opencv_oracle_test.cpp)
  target_include_directories(vision_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(vision_tests PRIVATE vision_opencv ${OpenCV_LIBS})
endif()
gtest_discover_tests(vision_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS vision
  ENVIRONMENT "LP_NUM_THREADS=2")

# The command line's own pieces (fx9_commands) without GL: fx9 preprocess's frame lists.
add_executable(tools_tests tools/frame_sequence_test.cpp)
target_link_libraries(tools_tests PRIVATE fx9_commands fx9_warnings GTest::gtest_main)
gtest_discover_tests(tools_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tools)
