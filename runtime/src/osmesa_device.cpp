#include <GL/osmesa.h>

#include <vector>

#include "device_backends.h"

namespace rt {

namespace {

void* osmesa_proc(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

class OSMesaDevice final : public Device {
 public:
  ~OSMesaDevice() override {
    if (context_) OSMesaDestroyContext(context_);
  }

  std::string init() {
    kind_ = DeviceKind::OSMesa;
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
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) return "OSMesaCreateContextAttribs could not create a 4.5 core context";
    make_current();
    if (!current_) return "OSMesaMakeCurrent failed";
    description_ = "OSMesa: ";
    return initialise_gl(osmesa_proc);
  }

  void make_current() override {
    // A 1x1 dummy buffer: all rendering goes to FBOs.
    current_ = OSMesaMakeCurrent(context_, dummy_, GL_UNSIGNED_BYTE, 1, 1);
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
