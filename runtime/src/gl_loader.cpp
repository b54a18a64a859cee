#include "gl_loader.h"

#include <dlfcn.h>

namespace rt {

GlLibrary::GlLibrary(const char* soname, const char* what, const char* package)
    : soname_(soname), what_(what), package_(package) {
  // RTLD_LOCAL: fx9 reaches every GL entry point through the library's GetProcAddress, so none
  // of its symbols need to be visible to other code in the process.
  handle_ = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (!handle_) {
    const char* why = dlerror();
    error_ = std::string(what) + " is not available: cannot load " + soname + " (" +
             (why ? why : "not found") + "); install the Debian package " + package;
  }
}

void* GlLibrary::symbol(const char* name) {
  if (!handle_) return nullptr;
  void* p = dlsym(handle_, name);
  if (!p && error_.empty())
    error_ = std::string(soname_) + " has no " + name + " (is " + what_ +
             " too old? it comes from the Debian package " + package_ + ")";
  return p;
}

}  // namespace rt
