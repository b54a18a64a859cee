# scene: what a material effect needs around it to be seen as its author saw it — meshes (built-in
# and files through Assimp), a D3DX camera, the standard semantics and annotations (DXSAS, FX
# Composer, RenderMonkey, XNA, DirectX SDK) bound with no arguments, textures named by
# annotations, and DXSAS scripts. On runtime and hostmath; fx9 run and fx9 view use it.
find_package(assimp CONFIG REQUIRED)
add_library(scene
  src/effect_scene.cpp
  src/shader_hosts.cpp
  src/camera.cpp
  src/sas.cpp
  src/resources.cpp
  src/script.cpp
  src/script_runner.cpp)
target_include_directories(scene PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fx9> PRIVATE src)
set_target_properties(scene PROPERTIES OUTPUT_NAME fx9_scene)
target_link_libraries(scene PUBLIC runtime hostmath PRIVATE fx9_warnings fx9_base assimp::assimp)
# Meshes: built-in (the teapot from Newell's patches) and files through Assimp.
target_sources(scene PRIVATE src/mesh.cpp src/builtin_meshes.cpp src/mesh_file.cpp)
