# fx9 in a GLFW window: the thesis's separable Gaussian on a real image, sigma on the arrow keys.
# Built with fx9 when GLFW's -dev package is there; on its own against an installed fx9:
#   cmake -S examples/window -B build-window -DCMAKE_PREFIX_PATH=/where/fx9/is/installed
cmake_minimum_required(VERSION 3.25)
project(fx9_window_example LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)

if(NOT TARGET fx9::runtime)
  find_package(fx9 0.1 CONFIG REQUIRED)
  set(FX9_EXAMPLE_EFFECTS ${fx9_EFFECTS_DIR})
endif()
find_package(glfw3 3.3 CONFIG REQUIRED)
add_executable(window_example main.cpp)
target_link_libraries(window_example PRIVATE fx9::runtime glfw)
target_compile_definitions(window_example PRIVATE EFFECTS_DIR="${FX9_EXAMPLE_EFFECTS}")
