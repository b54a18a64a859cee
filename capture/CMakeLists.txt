# capture: frames from cameras and video files, paired by timestamp — frame sources (GStreamer
# for file:, gst: and v4l2:; Aravis 0.8 for aravis: GenICam cameras, where libaravis-dev is
# installed), the timestamp pairing and the threaded two-camera capture. On runtime and hostmath
# (nothing here depends on tools/ or vision/); fx9 capture uses it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSTREAMER REQUIRED IMPORTED_TARGET gstreamer-1.0>=1.20 gstreamer-app-1.0
  gstreamer-video-1.0)
pkg_check_modules(ARAVIS QUIET IMPORTED_TARGET aravis-0.8)
add_library(capture src/frame.cpp src/pairing.cpp src/capture.cpp src/source.cpp
  src/gst_source.cpp src/frame_image.cpp)
target_include_directories(capture PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fx9> PRIVATE src)
set_target_properties(capture PROPERTIES OUTPUT_NAME fx9_capture)
target_link_libraries(capture PUBLIC runtime hostmath Threads::Threads
  PRIVATE fx9_warnings PkgConfig::GSTREAMER)
# What the installed package files ask for (cmake/install.cmake).
set(FX9_CAPTURE_PC_REQUIRES "gstreamer-app-1.0 gstreamer-video-1.0")
set(FX9_CAPTURE_ARAVIS OFF)
set(FX9_CAPTURE_DEB_ARAVIS "")
if(ARAVIS_FOUND)
  string(APPEND FX9_CAPTURE_PC_REQUIRES " aravis-0.8")
  set(FX9_CAPTURE_ARAVIS ON)
  set(FX9_CAPTURE_DEB_ARAVIS ", libaravis-dev")
  target_sources(capture PRIVATE src/aravis_source.cpp)
  target_compile_definitions(capture PRIVATE FX9_HAVE_ARAVIS=1)
  target_link_libraries(capture PRIVATE PkgConfig::ARAVIS)
  message(STATUS "fx9: Aravis ${ARAVIS_VERSION} found: aravis: sources")
else()
  message(STATUS "fx9: Aravis (libaravis-dev) not found: no aravis: sources")
endif()
set(FX9_CAPTURE_PC_REQUIRES ${FX9_CAPTURE_PC_REQUIRES} PARENT_SCOPE)
set(FX9_CAPTURE_ARAVIS ${FX9_CAPTURE_ARAVIS} PARENT_SCOPE)
set(FX9_CAPTURE_DEB_ARAVIS ${FX9_CAPTURE_DEB_ARAVIS} PARENT_SCOPE)
