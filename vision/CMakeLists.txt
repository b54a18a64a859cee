# vision: the thesis's stereo pipeline as a library on runtime and hostmath — stereo
# rectification (fused, two-pass, map), dense matching, view synthesis, Harris corners, the
# rectification proof picture, chessboard calibration of stereo pairs, and the yardsticks fx9
# bench compares the GPU paths against. fx9's commands, embedders and capture use it; it never
# uses tools/. Pictures (the proof) are drawn with cairo.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(vision
  src/effects.cpp
  src/stereo_rectifier.cpp
  src/stereo_matcher.cpp
  src/view_synthesizer.cpp
  src/harris_detector.cpp
  src/chessboard_calibration.cpp
  src/rectification_proof.cpp
  src/canvas.cpp
  src/copy_floor.cpp
  src/gl_rectifier.cpp)
target_include_directories(vision PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fx9>)
set_target_properties(vision PROPERTIES OUTPUT_NAME fx9_vision)
target_link_libraries(vision PUBLIC runtime hostmath PRIVATE fx9_warnings PkgConfig::CAIRO)

# OpenCV's CPU remap of the same calibration (vision_opencv), built where OpenCV is installed
# (scripts/setup --oracles): fx9 bench states the GPU paths against it, the OpenCV oracle tests
# check it. A yardstick, not part of the installed library (its header is not installed).
find_package(OpenCV QUIET COMPONENTS core imgproc calib3d)
if(OpenCV_FOUND)
  add_library(vision_opencv STATIC src/opencv_rectifier.cpp)
  set_target_properties(vision_opencv PROPERTIES OUTPUT_NAME fx9_vision_opencv)
  target_include_directories(vision_opencv SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(vision_opencv PUBLIC vision PRIVATE ${OpenCV_LIBS} fx9_warnings)
  message(STATUS "fx9: OpenCV ${OpenCV_VERSION} found: building vision_opencv (the CPU yardstick)")
endif()
