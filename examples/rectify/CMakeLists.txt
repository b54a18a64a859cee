# A stereo pair rectified through fx9::vision. Built with fx9; on its own against an installed fx9:
#   cmake -S examples/rectify -B build-rectify -DCMAKE_PREFIX_PATH=/where/fx9/is/installed
#   build-rectify/rectify_example /path/to/fx9/data out/
cmake_minimum_required(VERSION 3.25)
project(fx9_rectify_example LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)

if(NOT TARGET fx9::vision)
  find_package(fx9 0.1 CONFIG REQUIRED)
  set(FX9_EXAMPLE_EFFECTS ${fx9_EFFECTS_DIR})
endif()
add_executable(rectify_example main.cpp)
target_link_libraries(rectify_example PRIVATE fx9::vision)
target_compile_definitions(rectify_example PRIVATE EFFECTS_DIR="${FX9_EXAMPLE_EFFECTS}")
