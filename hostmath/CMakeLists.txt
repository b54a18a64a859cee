# hostmath: D3DX-compatible math and (planned) camera geometry on Eigen. No GL.
add_library(hostmath src/d3dx.cpp)
target_include_directories(hostmath PUBLIC include)
target_link_libraries(hostmath PUBLIC Eigen3::Eigen PRIVATE fx9_warnings)
