// Meshes for material effects: a triangle list with the vertex streams D3D9 effects read
// (POSITION, NORMAL, TEXCOORD0..7, TANGENT, BINORMAL, COLOR0, BLENDWEIGHT, BLENDINDICES),
// built in (sphere, cube, plane, torus, teapot) or read from a file through Assimp, in D3D9's
// conventions: left-handed (+z into the screen), clockwise front faces seen from outside (what
// the default CullMode = CCW keeps), texture v down (v = 0 is the image's top row).
//
//   scene::Mesh mesh;
//   if (std::string e = scene::load_mesh("teapot", mesh); !e.empty()) ... e ...
//   std::string error;
//   auto gpu = scene::upload_mesh(device, mesh, error);   // rt::VertexBuffer + rt::IndexBuffer
//   fx->draw_indexed_primitive(gpu->vertices, gpu->indices);
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hostmath/d3dx.h"
#include "runtime/buffers.h"

namespace scene {

constexpr size_t kMaxTexcoordSets = 8;
// The largest mesh fx9 builds (checked before anything of that size is allocated).
constexpr size_t kMaxMeshVertices = size_t(1) << 24;
constexpr size_t kMaxMeshTriangles = size_t(1) << 25;
constexpr uint64_t kMaxMeshFileBytes = uint64_t(1) << 30;
// How long a mesh import may take before it is given up (a 100 MB .x file takes about 10 s).
constexpr double kMeshImportSeconds = 120;

// A bounding sphere: all positions lie within `radius` of `centre` (the box's centre).
struct Bounds {
  hostmath::Vector3 centre, min, max;
  float radius = 0;
};

struct Mesh {
  // One entry per vertex; every array other than positions is empty or as long as positions.
  std::vector<hostmath::Vector3> positions, normals, tangents, binormals;
  std::array<std::vector<hostmath::Vector2>, kMaxTexcoordSets> texcoords;  // TEXCOORD0..7
  std::vector<hostmath::Vector4> colors;                                   // COLOR0, rgba
  std::vector<hostmath::Vector4> blend_weights;  // BLENDWEIGHT0: up to 4 bones, summing to 1
  std::vector<hostmath::Vector4> blend_indices;  // BLENDINDICES0: bone numbers (as UBYTE4 reads)
  std::vector<std::string> bones;                // the bone each blend index names
  std::vector<uint32_t> indices;                 // triangle list, three per triangle

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return indices.size() / 3; }
  // "" when the arrays agree in length, indices make whole triangles and stay in range.
  std::string check() const;
  Bounds bounds() const;

  // The vertex declaration and interleaved floats of what the mesh has, in this order:
  // POSITION0 (3), NORMAL0 (3), TEXCOORDn (2, each set present), TANGENT0 (3), BINORMAL0 (3),
  // COLOR0 (4), BLENDWEIGHT0 (4), BLENDINDICES0 (4). Positions with 3 floats read w = 1.
  std::vector<rt::VertexElement> layout() const;
  std::vector<float> interleaved() const;
};

// The mesh on the GPU, ready for Effect::draw_indexed_primitive.
struct GpuMesh {
  GpuMesh(const rt::Device& device, const Mesh& mesh);
  rt::VertexBuffer vertices;
  rt::IndexBuffer indices;
};
// Null with `error` when the mesh is inconsistent or the buffers cannot be made.
std::unique_ptr<GpuMesh> upload_mesh(const rt::Device& device, const Mesh& mesh,
                                     std::string& error);

// sphere, cube, plane, torus, teapot: each centred at the origin, fitting the unit sphere, with
// normals, texture coordinates, tangents and binormals (tangent along +u, binormal along +v,
// binormal = normal x tangent: textures read unmirrored from outside).
//   sphere: 32 slices x 16 stacks around +y, u = longitude (seam at +z), v from the top (+y).
//   cube:   edges 2/sqrt(3), 24 vertices, each face's texture upright (+y up; top and bottom
//           with -z up seen from above / +z seen from below).
//   plane:  the y = 0 square facing +y, corners at distance 1, 8 x 8 quads, u along +x, v
//           along -z (seen from above with +z up, the texture upright).
//   torus:  around +z (a ring facing the default camera), tube radius 0.3, centre 0.7.
//   teapot: Newell's 32 Bezier patches (the Utah teapot, +y up, spout toward +x), 8 x 8 quads
//           each, with texture coordinates wrapping around the body; open where the original is
//           (around the lid and at the spout's tip).
const std::vector<std::string>& builtin_mesh_names();
// False when `name` is not a built-in mesh.
bool builtin_mesh(const std::string& name, Mesh& out);

// A mesh file through Assimp: .x (text, binary, compressed), .obj, .3ds, .fbx, .dae, .ply and the
// rest Assimp reads. Triangulated; every mesh of the scene joined, placed by its node transforms;
// converted to D3D9's conventions: Assimp hands every format over right-handed with
// counter-clockwise front faces and v up (the .x reader converts D3D9's files that way), and
// fx9 converts back (z negated, winding reversed, v = 1 - v), so a .x file's positions, normals
// and texture coordinates come out exactly as written, an .obj's with z and v mirrored.
// Normals are generated (smooth) where missing, tangents and binormals from the texture
// coordinates where missing (or any frame around the normal when there are none). "" or an error
// naming the file ("teapot.x: error: ...").
// Assimp runs in a child process (fx9/isolated_process.h): Debian's Assimp crashes, loops and
// leaks on some malformed files, which then cost an error ("Assimp crashed (signal 11, SIGSEGV)
// on it", "did not finish in time") and nothing else; the import is killed after
// `timeout_seconds`.
std::string load_mesh_file(const std::string& path, Mesh& out,
                           double timeout_seconds = kMeshImportSeconds);
// The same from memory; `format_hint` is the file's extension without the dot ("x", "obj").
std::string load_mesh_memory(const void* data, size_t size, const std::string& format_hint,
                             const std::string& name, Mesh& out,
                             double timeout_seconds = kMeshImportSeconds);
// "sphere" | "cube" | "plane" | "torus" | "teapot" | a file.
std::string load_mesh(const std::string& name_or_path, Mesh& out);

// Recomputes tangents and binormals from texture-coordinate set 0 (per-triangle gradients,
// summed per vertex, made orthogonal to the normal); where there are no coordinates or they are
// degenerate, any orthonormal frame around the normal. Needs normals.
void compute_tangent_frames(Mesh& mesh);
// Moves and scales the mesh so that its bounds are the unit sphere at the origin.
void fit_unit_sphere(Mesh& mesh);

}  // namespace scene
