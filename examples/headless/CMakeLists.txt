# A program that uses an installed fx9: find_package, link, run an effect.
#   cmake -S examples/headless -B build-example -DCMAKE_PREFIX_PATH=/where/fx9/is/installed
cmake_minimum_required(VERSION 3.25)
project(fx9_headless_example LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(fx9 0.1 CONFIG REQUIRED)
add_executable(headless_example main.cpp)
target_link_libraries(headless_example PRIVATE fx9::runtime fx9::hostmath)
target_compile_definitions(headless_example PRIVATE EFFECTS_DIR="${fx9_EFFECTS_DIR}")
