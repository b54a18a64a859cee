# runtime: runs effect techniques on OpenGL (OSMesa by default, EGL) with D3D9's conventions.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

add_library(runtime
  src/gl.cpp
  src/device.cpp
  src/osmesa_device.cpp
  src/egl_device.cpp
  src/d3d9_decode.cpp
  src/texture.cpp
  src/renderer.cpp
  src/image.cpp
  src/effect.cpp)
target_include_directories(runtime PUBLIC include PRIVATE src)
target_link_libraries(runtime
  PUBLIC fx
  PRIVATE fx9_warnings PkgConfig::OSMESA PkgConfig::EGL PNG::PNG JPEG::JPEG)
