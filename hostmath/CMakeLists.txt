# hostmath: D3DX-compatible math and two-view camera geometry on Eigen. No GL.
add_library(hostmath INTERFACE)
target_link_libraries(hostmath INTERFACE Eigen3::Eigen)
