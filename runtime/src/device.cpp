#include "device_backends.h"

namespace rt {

std::unique_ptr<Device> create_device(DeviceKind kind, std::string& error) {
  switch (kind) {
    case DeviceKind::OSMesa:
      return create_osmesa_device(error);
    case DeviceKind::EGL:
      return create_egl_device(error);
    case DeviceKind::Application:
      error = "an application's context is used through create_device_for_current_context";
      return nullptr;
  }
  error = "unknown device kind";
  return nullptr;
}

namespace {

class ApplicationDevice final : public Device {
 public:
  std::string init(void* (*get_proc)(const char*)) {
    kind_ = DeviceKind::Application;
    description_ = "application context: ";
    return initialise_gl(get_proc);
  }
  void make_current() override {}  // the application's to do
};

}  // namespace

std::unique_ptr<Device> create_device_for_current_context(void* (*get_proc_address)(const char*),
                                                          std::string& error) {
  if (!get_proc_address) {
    error = "create_device_for_current_context needs the application's GetProcAddress";
    return nullptr;
  }
  auto d = std::make_unique<ApplicationDevice>();
  error = d->init(get_proc_address);
  if (!error.empty()) return nullptr;
  return d;
}

}  // namespace rt
