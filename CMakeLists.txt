cmake_minimum_required(VERSION 3.25)
project(fx9 VERSION 0.1.0 LANGUAGES C CXX)

# Quality switches; CI turns FX9_WERROR on, people may turn on a sanitizer build.
option(FX9_WERROR "Treat compiler warnings as errors" OFF)
option(FX9_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FX9_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FX9_BENCHMARKS "Build Google Benchmark programs" ON)
option(FX9_TESTS "Build the GoogleTest suites" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

add_library(fx9_warnings INTERFACE)
target_compile_options(fx9_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(FX9_WERROR)
  target_compile_options(fx9_warnings INTERFACE -Werror)
endif()

# glslang is built without RTTI, so UBSan's vptr check (which needs typeinfo) stays off.
if(FX9_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
  # GCC 12 reports false maybe-uninitialized warnings inside libstdc++ under ASan.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(fx9_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
if(FX9_FUZZ)
  # Coverage instrumentation for our own code; the fuzz targets link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# Dependencies, all from Debian packages (scripts/setup installs them).
# Threads must come before glslang: glslang's exported targets name Threads::Threads.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
# SPIRV-Cross's packages have no find_dependency: core first.
find_package(spirv_cross_core CONFIG REQUIRED)
find_package(spirv_cross_glsl CONFIG REQUIRED)
find_package(spirv_cross_msl CONFIG REQUIRED)
find_package(spirv_cross_hlsl CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

include(GNUInstallDirs)
add_subdirectory(base)
add_subdirectory(fx)
add_subdirectory(hostmath)
add_subdirectory(runtime)
add_subdirectory(scene)
add_subdirectory(capture)
add_subdirectory(vision)
add_subdirectory(tools)

include(cmake/install.cmake)
include(cmake/docs.cmake)

# The examples build against fx9's targets under the names an installed fx9 gives them.
add_library(fx9::runtime ALIAS runtime)
add_library(fx9::hostmath ALIAS hostmath)
add_library(fx9::fx ALIAS fx)
add_library(fx9::scene ALIAS scene)
add_library(fx9::capture ALIAS capture)
add_library(fx9::vision ALIAS vision)
set(FX9_EXAMPLE_EFFECTS ${PROJECT_SOURCE_DIR}/effects)
add_subdirectory(examples/rectify)
find_package(glfw3 3.3 CONFIG QUIET)
if(glfw3_FOUND)
  add_subdirectory(examples/window)
  message(STATUS "fx9: GLFW found: building examples/window")
endif()

if(FX9_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
if(FX9_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FX9_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
