#include "device_backends.h"

namespace rt {

std::unique_ptr<Device> create_device(DeviceKind kind, std::string& error) {
  switch (kind) {
    case DeviceKind::OSMesa:
      return create_osmesa_device(error);
    case DeviceKind::EGL:
      return create_egl_device(error);
  }
  error = "unknown device kind";
  return nullptr;
}

}  // namespace rt
