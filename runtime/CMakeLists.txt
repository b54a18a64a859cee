# runtime: runs effect techniques on OpenGL (OSMesa by default, EGL) with D3D9's conventions.
# OSMesa and EGL are opened with dlopen when a device is created (src/gl_loader.cpp), so nothing
# linking the runtime needs them installed to start; their headers give the types.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(EGL REQUIRED egl)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)

# Image and texture files need no GL: a target of their own, so hostmath's tests and tools read
# images without a GL context. OpenImageIO decodes block-compressed DDS surfaces and the formats
# fx9 has no reader of its own for (TGA, HDR, EXR, ...).
add_library(fx9_image src/image.cpp src/texture_file.cpp)
target_include_directories(fx9_image PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fx9>)
target_link_libraries(fx9_image PRIVATE fx9_warnings PNG::PNG JPEG::JPEG OpenImageIO::OpenImageIO)

add_library(runtime
  src/gl.cpp
  src/gl_loader.cpp
  src/device.cpp
  src/osmesa_device.cpp
  src/egl_device.cpp
  src/d3d9_decode.cpp
  src/texture.cpp
  src/texture_create.cpp
  src/buffers.cpp
  src/renderer.cpp
  src/parameter_store.cpp
  src/parameters.cpp
  src/sampler_binding.cpp
  src/draw_call.cpp
  src/effect.cpp
  src/shader.cpp
  src/gl_state.cpp)
target_include_directories(runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fx9> PRIVATE src)
set_target_properties(runtime PROPERTIES OUTPUT_NAME fx9_runtime)
target_link_libraries(runtime
  PUBLIC fx fx9_image
  PRIVATE fx9_warnings ${CMAKE_DL_LIBS})
target_include_directories(runtime SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS} ${EGL_INCLUDE_DIRS})
