# hostmath: D3DX-compatible math and the two-view camera geometry on Eigen. No GL.
add_library(hostmath
  src/d3dx.cpp
  src/camera.cpp
  src/distortion.cpp
  src/epipolar.cpp
  src/rectify.cpp
  src/grey_image.cpp
  src/chessboard.cpp
  src/calibration.cpp
  src/calibration_io.cpp
  src/opencv_yaml.cpp
  src/matching.cpp
  src/corner_file.cpp)
target_include_directories(hostmath PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fx9>)
set_target_properties(hostmath PROPERTIES OUTPUT_NAME fx9_hostmath)
find_package(tinyxml2 CONFIG REQUIRED)
# OpenCV's YAML calibration files are read through libyaml.
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
target_link_libraries(hostmath PUBLIC Eigen3::Eigen PRIVATE fx9_warnings fx9_base tinyxml2::tinyxml2
  PkgConfig::YAML)
