// A GL context behind one small interface. OSMesa (the default: a 4.5 core llvmpipe context
// with a 1x1 dummy buffer; everything renders into FBOs) and EGL (surfaceless Mesa platform,
// then the device platform: the path to real GPUs and what replaces OSMesa in newer Mesa).
// Creation applies D3D9's conventions once: glClipControl(UPPER_LEFT, ZERO_TO_ONE).
#pragma once

#include <memory>
#include <string>

#include "runtime/gl.h"

namespace rt {

enum class DeviceKind { OSMesa, EGL };

class Device {
 public:
  virtual ~Device() = default;
  const Gl& gl() const { return gl_; }
  DeviceKind kind() const { return kind_; }
  // "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6"
  const std::string& description() const { return description_; }
  virtual void make_current() = 0;

 protected:
  Gl gl_;
  DeviceKind kind_ = DeviceKind::OSMesa;
  std::string description_;
  // Loads GL, checks the version and sets the D3D9 conventions; "" on success.
  std::string initialise_gl(void* (*get_proc)(const char*));
};

// Creates a device; on failure returns null and says why in `error`.
std::unique_ptr<Device> create_device(DeviceKind kind, std::string& error);
bool parse_device_kind(const std::string& name, DeviceKind& kind);

}  // namespace rt
