# cmake --install: headers, the static (or -DBUILD_SHARED_LIBS=ON shared) libraries, the fx9
# tool, the thesis effects, a CMake package (find_package(fx9 CONFIG) -> fx9::fx, fx9::runtime,
# fx9::hostmath, fx9::scene, fx9::vision, fx9::capture) and a pkg-config file. tests/install/
# builds consumers against the result.
include(CMakePackageConfigHelpers)

set_target_properties(fx PROPERTIES EXPORT_NAME fx)
set_target_properties(runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(hostmath PROPERTIES EXPORT_NAME hostmath)
set_target_properties(scene PROPERTIES EXPORT_NAME scene)
set_target_properties(vision PROPERTIES EXPORT_NAME vision)
set_target_properties(capture PROPERTIES EXPORT_NAME capture)
set_target_properties(fx9_base PROPERTIES EXPORT_NAME base)
set_target_properties(fx9_image PROPERTIES EXPORT_NAME image)
set_target_properties(fx9_warnings PROPERTIES EXPORT_NAME warnings)

# Shared (-DBUILD_SHARED_LIBS=ON): versioned sonames (libfx9_fx.so.0 -> .so.0.1.0) and only the
# API namespaces exported (cmake/fx9.map).
if(BUILD_SHARED_LIBS)
  foreach(lib fx runtime hostmath scene vision capture fx9_base fx9_image)
    set_target_properties(${lib} PROPERTIES VERSION ${PROJECT_VERSION}
      SOVERSION ${PROJECT_VERSION_MAJOR})
    target_link_options(${lib} PRIVATE
      "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/fx9.map")
    set_property(TARGET ${lib} APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/fx9.map)
  endforeach()
endif()

# Components, one Debian package each (cpack, below): compiler (fx9, the front end that needs no
# GL, its man page, the effects), gl (fx9-gl, the commands that draw) and dev (headers, static
# libraries, CMake and pkg-config files: every rule that names no component). Shared libraries
# (-DBUILD_SHARED_LIBS=ON) go with the programs that load them.
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME dev)
install(TARGETS fx fx9_base EXPORT fx9Targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT compiler NAMELINK_COMPONENT dev)
install(TARGETS runtime hostmath scene vision capture fx9_image fx9_warnings EXPORT fx9Targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT gl NAMELINK_COMPONENT dev
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS fx9 RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT compiler)
# The GL tools, out of the PATH: the front end starts them (tools/gl_tools.cpp).
install(TARGETS fx9-gl RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/fx9 COMPONENT gl)
# man fx9 (tools/CMakeLists.txt generates it from the tool's help where help2man is installed).
if(TARGET fx9_man)
  install(FILES ${CMAKE_BINARY_DIR}/fx9.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
    COMPONENT compiler)
endif()
foreach(dir base/include/ fx/include/ hostmath/include/ runtime/include/ scene/include/
    capture/include/)
  install(DIRECTORY ${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fx9)
endforeach()
# vision's OpenCV yardstick is a build-tree library only (vision/CMakeLists.txt): its header stays.
install(DIRECTORY vision/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fx9
  PATTERN "opencv_rectifier.h" EXCLUDE)
install(DIRECTORY effects/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fx9/effects COMPONENT compiler
  FILES_MATCHING PATTERN "*.fx" PATTERN "*.fxh" PATTERN "README.md")

set(FX9_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fx9)
install(EXPORT fx9Targets NAMESPACE fx9:: DESTINATION ${FX9_CMAKE_DIR})
configure_package_config_file(cmake/fx9Config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/fx9Config.cmake
  INSTALL_DESTINATION ${FX9_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fx9ConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fx9Config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/fx9ConfigVersion.cmake DESTINATION ${FX9_CMAKE_DIR})

file(RELATIVE_PATH FX9_PC_TO_PREFIX "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig"
  "${CMAKE_INSTALL_PREFIX}")
configure_file(cmake/fx9.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fx9.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fx9.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# cpack -G DEB: three packages. fx9: the compiler (fx9 check, translate, disasm), its man page
# and the effects, needing no GL (a porter's CI installs only this). fx9-gl: the commands that
# draw; OSMesa and EGL are opened at run time, so dpkg-shlibdeps cannot see them: named here.
# fx9-dev: headers, static libraries and package files, with the -dev packages of what fx9
# links. The shared libraries each package's programs need come from dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME fx9)
set(CPACK_PACKAGE_VENDOR "fx9")
set(CPACK_PACKAGE_CONTACT "fx9 developers <fx9@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Direct3D 9 effects (.fx) on OpenGL")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL compiler gl dev)
set(CPACK_DEBIAN_COMPILER_PACKAGE_NAME fx9)
set(CPACK_DEBIAN_GL_PACKAGE_NAME fx9-gl)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME fx9-dev)
set(CPACK_COMPONENT_COMPILER_DESCRIPTION "the fx9 compiler: check and translate D3D9 effects (no GL)")
set(CPACK_COMPONENT_GL_DESCRIPTION "fx9's commands that draw: run, view, the stereo pipeline")
set(CPACK_COMPONENT_DEV_DESCRIPTION "fx9's headers, libraries, CMake and pkg-config files")
set(CPACK_DEBIAN_COMPILER_PACKAGE_RECOMMENDS "fx9-gl")
set(CPACK_DEBIAN_GL_PACKAGE_DEPENDS "fx9 (= ${PROJECT_VERSION}), libosmesa6, libegl1")
# fx9 capture opens video files and cameras through GStreamer's plugins (decodebin, videoconvert,
# v4l2src), which no library of fx9-gl links.
set(CPACK_DEBIAN_GL_PACKAGE_RECOMMENDS
  "gnuplot-nox, gstreamer1.0-plugins-base, gstreamer1.0-plugins-good")
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
  "fx9 (= ${PROJECT_VERSION}), libosmesa6, libegl1, libgl-dev, glslang-dev, spirv-tools, libspirv-cross-c-shared-dev, libeigen3-dev, nlohmann-json3-dev, libtinyxml2-dev, libyaml-dev, libpng-dev, libjpeg-dev, libopenimageio-dev, libassimp-dev, libcairo2-dev, libgstreamer1.0-dev, libgstreamer-plugins-base1.0-dev${FX9_CAPTURE_DEB_ARAVIS}, pkg-config")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
