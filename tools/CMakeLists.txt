add_executable(fx9 main.cpp translate_command.cpp run_command.cpp calibrate_command.cpp corners_command.cpp)
target_include_directories(fx9 PRIVATE .)
target_link_libraries(fx9 PRIVATE fx runtime hostmath fx9_base CLI11::CLI11 fx9_warnings)
# fx9 corners runs the bundled effects/harris_pipeline.fx (--effects overrides the folder).
target_compile_definitions(fx9 PRIVATE FX9_EFFECTS_DIR="${PROJECT_SOURCE_DIR}/effects")
