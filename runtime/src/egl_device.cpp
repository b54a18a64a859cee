#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <vector>

#include "device_backends.h"

namespace rt {

namespace {

void* egl_proc(const char* name) {
  return reinterpret_cast<void*>(eglGetProcAddress(name));
}

class EglDevice final : public Device {
 public:
  ~EglDevice() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      // No eglTerminate: the display is a per-process singleton that other devices may still
      // use, and terminating it unloads Mesa's driver (whose own allocations then show up as
      // unattributable leaks under LeakSanitizer).
    }
  }

  std::string init() {
    kind_ = DeviceKind::EGL;
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) return "EGL has no eglGetPlatformDisplayEXT";
    std::string why;
    // Mesa's surfaceless platform first (llvmpipe or a Mesa GPU driver), then a GPU through the
    // device platform (a vendor's EGL).
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ != EGL_NO_DISPLAY && try_display("surfaceless", why)) return finish();
    display_ = EGL_NO_DISPLAY;
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (query_devices) {
      EGLDeviceEXT devices[8];
      EGLint count = 0;
      if (query_devices(8, devices, &count)) {
        for (EGLint i = 0; i < count; ++i) {
          display_ = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          if (display_ != EGL_NO_DISPLAY && try_display("device " + std::to_string(i), why))
            return finish();
        }
      }
    }
    display_ = EGL_NO_DISPLAY;
    return "no EGL display gave a 4.5 core context" +
           (why.empty() ? std::string() : " (" + why + ")");
  }

  void make_current() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
  }

 private:
  bool try_display(const std::string& name, std::string& why) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
      why += name + ": eglInitialize failed; ";
      return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      why += name + ": no desktop GL; ";
      eglTerminate(display_);
      return false;
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                              4,
                              EGL_CONTEXT_MINOR_VERSION,
                              5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT ||
        !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      why += name + ": no 4.5 core context without a surface; ";
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      context_ = EGL_NO_CONTEXT;
      eglTerminate(display_);
      return false;
    }
    description_ = "EGL " + name + ": ";
    return true;
  }

  std::string finish() { return initialise_gl(egl_proc); }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Device> create_egl_device(std::string& error) {
  auto d = std::make_unique<EglDevice>();
  error = d->init();
  if (!error.empty()) return nullptr;
  return d;
}

}  // namespace rt
