# libFuzzer target for the whole front end: preprocess, parse, validate, translate (glslang,
# SPIRV-Cross). Built only with -DFX9_FUZZ=ON and clang; scripts/fuzz drives it.
add_executable(fx_fuzzer fx_fuzzer.cpp)
target_link_libraries(fx_fuzzer PRIVATE fx fx9_warnings)
target_compile_definitions(fx_fuzzer PRIVATE FX9_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_options(fx_fuzzer PRIVATE -fsanitize=fuzzer)

# The front end alone, stopping before glslang (TranslateOptions::hlsl_only): about ten times
# fx_fuzzer's executions a second over the lexer, preprocessor, parser, validator, assembly,
# fixed-function and HLSL emitter.
add_executable(frontend_fuzzer frontend_fuzzer.cpp)
target_link_libraries(frontend_fuzzer PRIVATE fx fx9_warnings)
target_compile_definitions(frontend_fuzzer PRIVATE FX9_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_options(frontend_fuzzer PRIVATE -fsanitize=fuzzer)

# The image readers: PNG, JPEG, PGM/PPM, PFM headers and payloads.
add_executable(image_fuzzer image_fuzzer.cpp)
target_link_libraries(image_fuzzer PRIVATE fx9_image fx9_warnings)
target_link_options(image_fuzzer PRIVATE -fsanitize=fuzzer)

# The texture-file reader: DDS containers and their surfaces (read_texture_memory).
add_executable(texture_fuzzer texture_fuzzer.cpp)
find_package(OpenImageIO CONFIG REQUIRED)
target_link_libraries(texture_fuzzer PRIVATE fx9_image fx9_warnings OpenImageIO::OpenImageIO)
target_link_options(texture_fuzzer PRIVATE -fsanitize=fuzzer)

# The calibration readers: OpenCV XML and YAML, fx9 corner files.
add_executable(calibration_fuzzer calibration_fuzzer.cpp)
target_link_libraries(calibration_fuzzer PRIVATE hostmath fx9_warnings)
target_link_options(calibration_fuzzer PRIVATE -fsanitize=fuzzer)

# Compiled effects and shaders: D3D9 bytecode, fx_2_0, XNB / XNA-effect wrappers (fx/binary.h).
add_executable(binary_fuzzer binary_fuzzer.cpp)
target_link_libraries(binary_fuzzer PRIVATE fx fx9_warnings)
target_link_options(binary_fuzzer PRIVATE -fsanitize=fuzzer)

# The mesh readers: Assimp's .x (text and binary) and .obj importers and fx9's joining.
add_executable(mesh_fuzzer mesh_fuzzer.cpp)
target_link_libraries(mesh_fuzzer PRIVATE scene fx9_warnings)
target_link_options(mesh_fuzzer PRIVATE -fsanitize=fuzzer)

# The DXSAS script parser (scene::parse_scripts), parse only: no GL context.
add_executable(script_fuzzer script_fuzzer.cpp)
target_link_libraries(script_fuzzer PRIVATE scene fx9_warnings)
target_link_options(script_fuzzer PRIVATE -fsanitize=fuzzer)
