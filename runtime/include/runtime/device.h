// A GL context behind one small interface. OSMesa (the default: a 4.5 core llvmpipe context
// with a 1x1 dummy buffer; everything renders into FBOs) and EGL (surfaceless Mesa platform,
// then the device platform: the path to real GPUs and what replaces OSMesa in newer Mesa).
// Creation applies D3D9's conventions once: glClipControl(UPPER_LEFT, ZERO_TO_ONE).
// Or the application's own context (create_device_for_current_context): fx9 then sets its
// conventions in each effect's Begin and puts the application's GL state back in End.
#pragma once

#include <memory>
#include <string>

#include "runtime/gl.h"

namespace rt {

enum class DeviceKind { OSMesa, EGL, Application };

class Device {
 public:
  virtual ~Device() = default;
  const Gl& gl() const { return gl_; }
  DeviceKind kind() const { return kind_; }
  // "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6"
  const std::string& description() const { return description_; }
  virtual void make_current() = 0;
  // False for an application's context: fx9 must leave its GL state as it found it.
  bool owns_context() const { return kind_ != DeviceKind::Application; }

 protected:
  Gl gl_;
  DeviceKind kind_ = DeviceKind::OSMesa;
  std::string description_;
  // Loads GL, checks the version and sets the D3D9 conventions; "" on success.
  std::string initialise_gl(void* (*get_proc)(const char*));
};

// Creates a device with a context of its own (OSMesa or EGL); on failure returns null and says
// why in `error`.
std::unique_ptr<Device> create_device(DeviceKind kind, std::string& error);

// fx9 in the application's GL 4.5 context, current on the calling thread now and whenever fx9 is
// called (SDL2, GLFW, Qt, a test's OSMesa context). Entry points come from the application's
// loader: SDL_GL_GetProcAddress, or for GLFW
//   [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }
// Each effect's End() (unless Begin got kDoNotSaveState) and each Renderer and Texture call
// leave the context's GL state as they found it (runtime/gl_state.h lists what that covers).
// The device does not own the context: destroy fx9's objects before the context.
std::unique_ptr<Device> create_device_for_current_context(void* (*get_proc_address)(const char*),
                                                          std::string& error);
bool parse_device_kind(const std::string& name, DeviceKind& kind);

}  // namespace rt
