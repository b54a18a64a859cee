// Mesh files through Assimp, joined into one scene::Mesh in D3D9's conventions.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <string_view>
#include <utility>

#include "fx9/isolated_process.h"
#include "scene/mesh.h"

namespace scene {

namespace {

using hostmath::Vector3;

// Assimp hands every format over right-handed, counter-clockwise, v up (its .x reader converts
// D3D9's files that way). The import itself stays there: triangulated, sorted by primitive type
// (points and lines are skipped when joining), degenerate triangles removed, normals made where
// the file has none. Then, as a second step, ConvertToLeftHanded (z negated, winding reversed,
// v = 1 - v) turns it into D3D9's: in one ReadFile Assimp generates the normals from mirrored
// triangles not yet rewound, which points them inwards. Tangents are fx9's
// (compute_tangent_frames) where the file has none.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_SortByPType |
                                  aiProcess_FindDegenerates | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_LimitBoneWeights |
                                  aiProcess_ValidateDataStructure;
constexpr unsigned kConvertFlags = aiProcess_ConvertToLeftHanded;

void configure(Assimp::Importer& importer) {
  importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_LBW_MAX_WEIGHTS, 4);
}

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Positions beyond this are a broken file rather than a model (and would overflow bounds).
constexpr float kMaxCoordinate = 1e18f;

Vector3 to_vec(const aiVector3D& v) { return {v.x, v.y, v.z}; }

// Every mesh of every node, placed by the node's transform (parent first), into `out`.
std::string join_scene(const aiScene& scene, Mesh& out) {
  struct Instance {
    const aiMesh* mesh;
    aiMatrix4x4 transform;
  };
  std::vector<Instance> instances;
  size_t vertices = 0, triangles = 0;
  // Depth-first without recursion: a deep node tree cannot exhaust the stack.
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> todo;
  if (scene.mRootNode) todo.push_back({scene.mRootNode, scene.mRootNode->mTransformation});
  while (!todo.empty()) {
    auto [node, transform] = todo.back();
    todo.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      if (node->mMeshes[i] >= scene.mNumMeshes) return "a node names mesh " +
                                                       std::to_string(node->mMeshes[i]) +
                                                       " of " + std::to_string(scene.mNumMeshes);
      const aiMesh* m = scene.mMeshes[node->mMeshes[i]];
      if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      vertices += m->mNumVertices;
      triangles += m->mNumFaces;
      // Checked as instances are counted, before anything of that size is allocated.
      if (vertices > kMaxMeshVertices)
        return "the mesh has more than " + std::to_string(kMaxMeshVertices) + " vertices";
      if (triangles > kMaxMeshTriangles)
        return "the mesh has more than " + std::to_string(kMaxMeshTriangles) + " triangles";
      instances.push_back({m, transform});
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      todo.push_back({node->mChildren[c], transform * node->mChildren[c]->mTransformation});
  }
  if (triangles == 0) return "no triangles (the file holds no faces, or only points and lines)";

  bool any_uv[kMaxTexcoordSets] = {}, any_colors = false, any_bones = false;
  for (const Instance& in : instances) {
    for (size_t s = 0; s < kMaxTexcoordSets; ++s) any_uv[s] |= in.mesh->HasTextureCoords(unsigned(s));
    any_colors |= in.mesh->HasVertexColors(0);
    any_bones |= in.mesh->HasBones();
  }
  out = Mesh();
  out.positions.reserve(vertices);
  out.normals.reserve(vertices);
  out.indices.reserve(triangles * 3);
  for (size_t s = 0; s < kMaxTexcoordSets; ++s)
    if (any_uv[s]) out.texcoords[s].reserve(vertices);
  std::vector<Vector3> file_tangents(vertices), file_binormals(vertices);
  std::vector<bool> has_file_frame(vertices, false);
  std::map<std::string, uint32_t> bone_numbers;

  for (const Instance& in : instances) {
    const aiMesh& m = *in.mesh;
    uint32_t base = uint32_t(out.positions.size());
    aiMatrix3x3 linear(in.transform);
    float det = linear.Determinant();
    // Normals go through the inverse transpose; a mirroring transform (det < 0) also reverses
    // the winding so that front faces stay clockwise.
    aiMatrix3x3 normal_matrix = linear;
    if (std::fabs(det) > 1e-30f) normal_matrix = aiMatrix3x3(linear).Inverse().Transpose();
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      aiVector3D p = in.transform * m.mVertices[v];
      if (!finite(p) || std::fabs(p.x) > kMaxCoordinate || std::fabs(p.y) > kMaxCoordinate ||
          std::fabs(p.z) > kMaxCoordinate)
        return "vertex " + std::to_string(v) + " has a position that is not a finite number below 1e18";
      out.positions.push_back(to_vec(p));
      aiVector3D n = m.HasNormals() ? normal_matrix * m.mNormals[v] : aiVector3D(0, 0, 0);
      out.normals.push_back(finite(n) ? hostmath::Vec3Normalize(to_vec(n)) : Vector3{});
      for (size_t s = 0; s < kMaxTexcoordSets; ++s)
        if (any_uv[s]) {
          aiVector3D t = m.HasTextureCoords(unsigned(s)) ? m.mTextureCoords[s][v] : aiVector3D();
          out.texcoords[s].push_back({t.x, t.y});
        }
      if (any_colors) {
        aiColor4D c = m.HasVertexColors(0) ? m.mColors[0][v] : aiColor4D(1, 1, 1, 1);
        out.colors.push_back({c.r, c.g, c.b, c.a});
      }
      if (m.HasTangentsAndBitangents()) {
        file_tangents[base + v] = hostmath::Vec3Normalize(to_vec(linear * m.mTangents[v]));
        file_binormals[base + v] = hostmath::Vec3Normalize(to_vec(linear * m.mBitangents[v]));
        has_file_frame[base + v] = finite(m.mTangents[v]) && finite(m.mBitangents[v]);
      }
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines sorted out above
      uint32_t a = face.mIndices[0], b = face.mIndices[1], c = face.mIndices[2];
      if (a >= m.mNumVertices || b >= m.mNumVertices || c >= m.mNumVertices)
        return "a face refers to vertex " + std::to_string(std::max({a, b, c})) + " of " +
               std::to_string(m.mNumVertices);
      if (det < 0) std::swap(b, c);
      out.indices.insert(out.indices.end(), {base + a, base + b, base + c});
    }
    if (any_bones) {
      // Up to four (weight, bone) pairs per vertex (LimitBoneWeights), strongest first.
      std::vector<std::vector<std::pair<float, uint32_t>>> influences(m.mNumVertices);
      for (unsigned b = 0; b < m.mNumBones; ++b) {
        const aiBone& bone = *m.mBones[b];
        auto [it, added] = bone_numbers.emplace(bone.mName.C_Str(), uint32_t(bone_numbers.size()));
        if (added) out.bones.push_back(it->first);
        for (unsigned w = 0; w < bone.mNumWeights; ++w)
          if (bone.mWeights[w].mVertexId < m.mNumVertices)
            influences[bone.mWeights[w].mVertexId].push_back({bone.mWeights[w].mWeight, it->second});
      }
      for (auto& list : influences) {
        std::sort(list.begin(), list.end(), [](auto& x, auto& y) { return x.first > y.first; });
        if (list.size() > 4) list.resize(4);
        float w[4] = {0, 0, 0, 0}, ix[4] = {0, 0, 0, 0}, sum = 0;
        for (size_t k = 0; k < list.size(); ++k) sum += list[k].first;
        for (size_t k = 0; k < list.size(); ++k) {
          w[k] = sum > 0 ? list[k].first / sum : 0;
          ix[k] = float(list[k].second);
        }
        out.blend_weights.push_back({w[0], w[1], w[2], w[3]});
        out.blend_indices.push_back({ix[0], ix[1], ix[2], ix[3]});
      }
    }
  }
  compute_tangent_frames(out);
  for (size_t v = 0; v < out.positions.size(); ++v)
    if (has_file_frame[v]) {
      out.tangents[v] = file_tangents[v];
      out.binormals[v] = file_binormals[v];
    }
  return out.check();
}

// What the import child sends: kAssimpDone once Assimp has returned (so that a crash after it is
// fx9's, not Assimp's), then kError + the message or kMesh + the arrays.
constexpr char kAssimpDone = 'A', kError = 'E', kMesh = 'M';

template <typename T>
void put_array(std::string& bytes, const std::vector<T>& values) {
  uint64_t n = values.size();
  bytes.append(reinterpret_cast<const char*>(&n), sizeof n);
  if (n) bytes.append(reinterpret_cast<const char*>(values.data()), n * sizeof(T));
}

std::string serialise(const Mesh& mesh) {
  std::string bytes(1, kMesh);
  put_array(bytes, mesh.positions);
  put_array(bytes, mesh.normals);
  put_array(bytes, mesh.tangents);
  put_array(bytes, mesh.binormals);
  for (const auto& set : mesh.texcoords) put_array(bytes, set);
  put_array(bytes, mesh.colors);
  put_array(bytes, mesh.blend_weights);
  put_array(bytes, mesh.blend_indices);
  put_array(bytes, mesh.indices);
  uint64_t bones = mesh.bones.size();
  bytes.append(reinterpret_cast<const char*>(&bones), sizeof bones);
  for (const std::string& b : mesh.bones) put_array(bytes, std::vector<char>(b.begin(), b.end()));
  return bytes;
}

// Reads what serialise wrote; false when the bytes end early or hold more than a mesh may.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  bool count(uint64_t& n) {
    if (bytes_.size() < sizeof n) return false;
    std::memcpy(&n, bytes_.data(), sizeof n);
    bytes_.remove_prefix(sizeof n);
    return true;
  }
  template <typename T>
  bool array(std::vector<T>& values) {
    uint64_t n;
    if (!count(n) || n > bytes_.size() / sizeof(T)) return false;
    values.resize(n);
    if (n) std::memcpy(values.data(), bytes_.data(), n * sizeof(T));
    bytes_.remove_prefix(n * sizeof(T));
    return true;
  }
  bool done() const { return bytes_.empty(); }

 private:
  std::string_view bytes_;
};

bool deserialise(std::string_view bytes, Mesh& mesh) {
  Reader r(bytes);
  bool ok = r.array(mesh.positions) && r.array(mesh.normals) && r.array(mesh.tangents) &&
            r.array(mesh.binormals);
  for (auto& set : mesh.texcoords) ok = ok && r.array(set);
  ok = ok && r.array(mesh.colors) && r.array(mesh.blend_weights) && r.array(mesh.blend_indices) &&
       r.array(mesh.indices);
  uint64_t bones = 0;
  if (!ok || !r.count(bones) || bones > kMaxMeshVertices) return false;
  for (uint64_t b = 0; b < bones; ++b) {
    std::vector<char> name;
    if (!r.array(name)) return false;
    mesh.bones.emplace_back(name.begin(), name.end());
  }
  return r.done();
}

// Runs the import in a child process (fx9::run_isolated): `read` is ReadFile or
// ReadFileFromMemory on the child's importer. The child's address space is capped at 8 GiB
// plus 16 bytes per byte of file, far above what a real mesh of that size needs, so that a count
// in a broken file that asks for terabytes fails there instead of swapping the machine.
std::string import_isolated(const std::function<const aiScene*(Assimp::Importer&)>& read,
                            uint64_t file_bytes, const std::string& name, Mesh& out,
                            double timeout_seconds) {
  fx9::IsolationOptions options;
  options.timeout_seconds = timeout_seconds;
  options.address_space_bytes = (uint64_t(8) << 30) + 16 * file_bytes;
  fx9::IsolatedRun run = fx9::run_isolated(
      [&](fx9::ChildChannel& channel) {
        Assimp::Importer importer;
        configure(importer);
        const aiScene* scene = read(importer);
        if (scene) scene = importer.ApplyPostProcessing(kConvertFlags);
        channel.send(&kAssimpDone, 1);
        if (!scene) {
          std::string why = importer.GetErrorString();
          channel.send(kError +
                       ("cannot read the mesh: " + (why.empty() ? "unknown format" : why)));
          return;
        }
        Mesh mesh;
        std::string e = join_scene(*scene, mesh);
        channel.send(e.empty() ? serialise(mesh) : kError + e);
      },
      options);
  std::string_view output = run.output;
  bool assimp_done = !output.empty() && output[0] == kAssimpDone;
  if (run.outcome != fx9::IsolatedRun::Outcome::finished) {
    if (assimp_done)  // fx9's own conversion failed: a bug, whatever the file holds
      return name + ": error: internal error: fx9's mesh conversion " + run.describe() +
             " (please report it with the file)";
    return name + ": error: cannot read the mesh: Assimp " + run.describe() +
           (run.outcome == fx9::IsolatedRun::Outcome::timed_out
                ? " (" + std::to_string(timeout_seconds) + " s) on it"
                : " on it");
  }
  if (!assimp_done || output.size() < 2)
    return name + ": error: internal error: the mesh import sent nothing back";
  output.remove_prefix(1);
  if (output[0] == kError) return name + ": error: " + std::string(output.substr(1));
  Mesh mesh;
  if (output[0] != kMesh || !deserialise(output.substr(1), mesh) || !mesh.check().empty())
    return name + ": error: internal error: the mesh import sent back a broken mesh";
  out = std::move(mesh);
  return "";
}

}  // namespace

std::string load_mesh_file(const std::string& path, Mesh& out, double timeout_seconds) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return path + ": error: " + (std::filesystem::exists(path, ec) ? "not a file" : "no such file");
  uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return path + ": error: cannot read its size: " + ec.message();
  if (size > kMaxMeshFileBytes)
    return path + ": error: " + std::to_string(size) + " bytes (mesh files of at most " +
           std::to_string(kMaxMeshFileBytes) + " are read)";
  return import_isolated(
      [&](Assimp::Importer& importer) { return importer.ReadFile(path, kImportFlags); }, size, path,
      out, timeout_seconds);
}

std::string load_mesh_memory(const void* data, size_t size, const std::string& format_hint,
                             const std::string& name, Mesh& out, double timeout_seconds) {
  if (size == 0) return name + ": error: the mesh file is empty";
  if (size > kMaxMeshFileBytes)
    return name + ": error: " + std::to_string(size) + " bytes (mesh files of at most " +
           std::to_string(kMaxMeshFileBytes) + " are read)";
  return import_isolated(
      [&](Assimp::Importer& importer) {
        return importer.ReadFileFromMemory(data, size, kImportFlags, format_hint.c_str());
      },
      size, name, out, timeout_seconds);
}

std::string load_mesh(const std::string& name_or_path, Mesh& out) {
  if (builtin_mesh(name_or_path, out)) return "";
  std::error_code ec;
  if (!std::filesystem::exists(name_or_path, ec) &&
      name_or_path.find_first_of("./\\") == std::string::npos) {
    std::string names;
    for (const std::string& n : builtin_mesh_names()) names += (names.empty() ? "" : ", ") + n;
    return name_or_path + ": error: not a built-in mesh (" + names + ") or a mesh file";
  }
  return load_mesh_file(name_or_path, out);
}

}  // namespace scene
