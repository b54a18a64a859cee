# fx: the effect language. Parses .fx files and translates each pass to GLSL through glslang
# and SPIRV-Cross. No GL here.
add_library(fx
  src/diagnostics.cpp
  src/lexer.cpp
  src/preprocessor.cpp
  src/parser.cpp
  src/ast.cpp
  src/states.cpp
  src/validate.cpp
  src/hlsl_emitter.cpp
  src/asm_shader.cpp
  src/asm/model.cpp
  src/asm/text_parser.cpp
  src/asm/hlsl_writer.cpp
  src/fixed_function.cpp
  src/glslang_backend.cpp
  src/compiler_process.cpp
  src/glsl_backend.cpp
  src/translator.cpp
  src/d3d10_objects.cpp
  src/d3d10_states.cpp
  src/effect_compiler.cpp
  src/target_backends.cpp
  src/bytecode/shader_bytecode.cpp
  src/bytecode/effect_binary.cpp
  src/bytecode/preshader.cpp
  src/bytecode/binary.cpp)
target_include_directories(fx PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fx9> PRIVATE src)
set_target_properties(fx PROPERTIES OUTPUT_NAME fx9_fx)
# glslang's headers declare the HLSL entry points only with ENABLE_HLSL.
target_compile_definitions(fx PRIVATE ENABLE_HLSL ENABLE_OPT=1)
target_link_libraries(fx
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fx9_warnings fx9_base
          glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-static
          spirv-cross-msl spirv-cross-hlsl spirv-cross-glsl spirv-cross-core)
