#include <EGL/egl.h>  // types and constants only: the entry points come from dlopen
#include <EGL/eglext.h>

#include <vector>

#include "device_backends.h"
#include "gl_loader.h"

namespace rt {

namespace {

// The EGL entry points fx9 calls, from libEGL.so.1 (GLVND's, which picks the vendor's driver)
// opened on first use; extensions come through GetProcAddress.
struct EglApi {
  EglApi() {
    lib.load(get_proc_address, "eglGetProcAddress");
    lib.load(initialize, "eglInitialize");
    lib.load(terminate, "eglTerminate");
    lib.load(bind_api, "eglBindAPI");
    lib.load(create_context, "eglCreateContext");
    lib.load(destroy_context, "eglDestroyContext");
    lib.load(make_current, "eglMakeCurrent");
  }
  GlLibrary lib{"libEGL.so.1", "EGL", "libegl1"};
  decltype(&::eglGetProcAddress) get_proc_address = nullptr;
  decltype(&::eglInitialize) initialize = nullptr;
  decltype(&::eglTerminate) terminate = nullptr;
  decltype(&::eglBindAPI) bind_api = nullptr;
  decltype(&::eglCreateContext) create_context = nullptr;
  decltype(&::eglDestroyContext) destroy_context = nullptr;
  decltype(&::eglMakeCurrent) make_current = nullptr;
};

const EglApi& egl() {
  static const EglApi api;  // thread-safe first use; never closed
  return api;
}

void* egl_proc(const char* name) {
  return reinterpret_cast<void*>(egl().get_proc_address(name));
}

class EglDevice final : public Device {
 public:
  ~EglDevice() override {
    if (display_ != EGL_NO_DISPLAY) {
      egl().make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) egl().destroy_context(display_, context_);
      // No eglTerminate: the display is a per-process singleton that other devices may still
      // use, and terminating it unloads Mesa's driver (whose own allocations then show up as
      // unattributable leaks under LeakSanitizer).
    }
  }

  std::string init() {
    kind_ = DeviceKind::EGL;
    if (!egl().lib.error().empty()) return egl().lib.error();
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        egl().get_proc_address("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) return "EGL has no eglGetPlatformDisplayEXT";
    std::string why;
    // Mesa's surfaceless platform first (llvmpipe or a Mesa GPU driver), then a GPU through the
    // device platform (a vendor's EGL).
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ != EGL_NO_DISPLAY && try_display("surfaceless", why)) return finish();
    display_ = EGL_NO_DISPLAY;
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl().get_proc_address("eglQueryDevicesEXT"));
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
    egl().make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
  }

 private:
  bool try_display(const std::string& name, std::string& why) {
    EGLint major = 0, minor = 0;
    if (!egl().initialize(display_, &major, &minor)) {
      why += name + ": eglInitialize failed; ";
      return false;
    }
    if (!egl().bind_api(EGL_OPENGL_API)) {
      why += name + ": no desktop GL; ";
      egl().terminate(display_);
      return false;
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                              4,
                              EGL_CONTEXT_MINOR_VERSION,
                              5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    context_ = egl().create_context(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT ||
        !egl().make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      why += name + ": no 4.5 core context without a surface; ";
      if (context_ != EGL_NO_CONTEXT) egl().destroy_context(display_, context_);
      context_ = EGL_NO_CONTEXT;
      egl().terminate(display_);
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
