#include <GL/osmesa.h>  // types and constants only: the entry points come from dlopen

#include <vector>

#include "device_backends.h"
#include "gl_loader.h"

namespace rt {

namespace {

// The four OSMesa entry points fx9 calls, from libOSMesa.so.8 opened on first use.
struct OSMesaApi {
  OSMesaApi() {
    lib.load(create_context_attribs, "OSMesaCreateContextAttribs");
    lib.load(make_current, "OSMesaMakeCurrent");
    lib.load(destroy_context, "OSMesaDestroyContext");
    lib.load(get_proc_address, "OSMesaGetProcAddress");
  }
  GlLibrary lib{"libOSMesa.so.8", "OSMesa", "libosmesa6"};
  decltype(&::OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;
  decltype(&::OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&::OSMesaGetProcAddress) get_proc_address = nullptr;
};

const OSMesaApi& osmesa() {
  static const OSMesaApi api;  // thread-safe first use; never closed
  return api;
}

void* osmesa_proc(const char* name) {
  return reinterpret_cast<void*>(osmesa().get_proc_address(name));
}

class OSMesaDevice final : public Device {
 public:
  ~OSMesaDevice() override {
    if (context_) osmesa().destroy_context(context_);
  }

  std::string init() {
    kind_ = DeviceKind::OSMesa;
    if (!osmesa().lib.error().empty()) return osmesa().lib.error();
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           4,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           5,
                           0};
    context_ = osmesa().create_context_attribs(attribs, nullptr);
    if (!context_) return "OSMesaCreateContextAttribs could not create a 4.5 core context";
    make_current();
    if (!current_) return "OSMesaMakeCurrent failed";
    description_ = "OSMesa: ";
    return initialise_gl(osmesa_proc);
  }

  void make_current() override {
    // A 1x1 dummy buffer: all rendering goes to FBOs.
    current_ = osmesa().make_current(context_, dummy_, GL_UNSIGNED_BYTE, 1, 1);
  }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char dummy_[4] = {};
  bool current_ = false;
};

}  // namespace

std::unique_ptr<Device> create_osmesa_device(std::string& error) {
  auto d = std::make_unique<OSMesaDevice>();
  error = d->init();
  if (!error.empty()) return nullptr;
  return d;
}

}  // namespace rt
