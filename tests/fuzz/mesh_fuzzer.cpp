// Fuzzes the mesh readers: what fx9 run --mesh and fx9 view read from the user, through Assimp
// (ReadFileFromMemory with a format hint) and fx9's joining and conversion. The first byte picks
// the format hint, the rest is the file. A successful load must give a consistent mesh: arrays
// of one length, whole triangles, indices in range, finite bounds; a failed one an error naming
// the file, and never fx9's "internal error" (a crash in fx9's conversion, or a broken reply).
// Assimp runs in a child process (load_mesh_memory isolates it), so its own crashes, hangs and
// leaks on malformed files are errors here, as they are for users: Debian's Assimp 5.2.5
// dereferences null on some .x files, leaks gigabytes on others' error paths and loops on
// malformed .ply headers. libFuzzer sees no coverage from the child, so this run mutates the
// seeds blindly; it checks the isolation, the reply and the validation, not Assimp's readers
// (which OSS-Fuzz covers). The hints are .x and .obj, the formats D3D9 material effects came with.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <string>

#include "scene/mesh.h"

// Assimp sizes its arrays from counts in the file before it reads them (a .x mesh claiming 2^30
// vertices asks for 12 GiB), and the child's address-space cap is off under ASan. So allocations
// go through malloc here, and one over 256 MiB throws std::bad_alloc, as a real failed allocation
// does: the child (a copy of this process) stays small, and Assimp turns that into an import
// error, which is what fx9 must then handle.
namespace {
constexpr size_t kLargestAllocation = size_t(256) << 20;
void* allocate(size_t n) {
  if (n > kLargestAllocation) throw std::bad_alloc();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(size_t n) { return allocate(n); }
void* operator new[](size_t n) { return allocate(n); }
void* operator new(size_t n, const std::nothrow_t&) noexcept {
  return n > kLargestAllocation ? nullptr : std::malloc(n ? n : 1);
}
void* operator new[](size_t n, const std::nothrow_t&) noexcept {
  return n > kLargestAllocation ? nullptr : std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 256 * 1024) return 0;
  static const char* kHints[] = {"x", "obj"};
  scene::Mesh mesh;
  // 5 s: well inside libFuzzer's -timeout, so that an Assimp loop is the import's timeout.
  std::string error =
      scene::load_mesh_memory(data + 1, size - 1, kHints[data[0] % 2], "fuzz", mesh, 5);
  if (error.empty()) {
    if (!mesh.check().empty()) __builtin_trap();
    scene::Bounds b = mesh.bounds();
    if (!std::isfinite(b.radius)) __builtin_trap();
    if (mesh.interleaved().size() != mesh.vertex_count() * [&] {
          size_t n = 0;
          for (const rt::VertexElement& e : mesh.layout()) n += e.components;
          return n;
        }())
      __builtin_trap();
  } else if (error.rfind("fuzz: error: ", 0) != 0 ||
             error.find("internal error") != std::string::npos) {
    __builtin_trap();  // every error names the file; fx9's own failures are bugs
  }
  return 0;
}
