# base: the few helpers every layer above needs and no library provides. No GL, no Eigen.
add_library(fx9_base src/atomic_file.cpp src/isolated_process.cpp)
target_include_directories(fx9_base PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fx9>)
target_link_libraries(fx9_base PRIVATE fx9_warnings)
