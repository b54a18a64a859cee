// The GL libraries a device is created on (OSMesa, EGL), opened when the device is created
// rather than by the dynamic loader at program start: a program that links the runtime but only
// compiles effects (fx9 check, a CI job's embedder) runs where no GL is installed, and starts
// without loading Mesa and LLVM.
#pragma once

#include <string>

namespace rt {

// A backend library opened once per process (dlopen of `soname`) and kept open: Mesa's drivers
// are not made to be unloaded, and a device may outlive whoever asked for it.
class GlLibrary {
 public:
  // `package` is the Debian package that installs `soname`, named in the error.
  GlLibrary(const char* soname, const char* what, const char* package);

  // "" once the library is open and every entry point load() asked for was found; otherwise
  // what is missing and which package provides it.
  const std::string& error() const { return error_; }

  // Looks `name` up and stores it in `fn` (null, and error() set, when the library has none).
  template <class Fn>
  void load(Fn& fn, const char* name) {
    fn = reinterpret_cast<Fn>(symbol(name));
  }

 private:
  void* symbol(const char* name);

  void* handle_ = nullptr;
  const char* soname_;
  const char* what_;
  const char* package_;
  std::string error_;
};

}  // namespace rt
