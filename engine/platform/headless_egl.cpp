// glcorearb.h (through gl.hpp) must come before any header that includes GL/gl.h.
#include "engine/platform/headless_backend.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace sks::platform {

namespace {

std::runtime_error egl_error(const std::string& what) { return std::runtime_error("headless OpenGL context (EGL): " + what); }

std::string egl_code() {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", static_cast<unsigned>(eglGetError()));
  return text;
}

void* egl_proc_address(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

template <class F>
F extension(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

bool has_word(const char* list, const char* word) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(word);
  for (const char* at = std::strstr(list, word); at != nullptr; at = std::strstr(at + 1, word))
    if ((at == list || at[-1] == ' ') && (at[n] == ' ' || at[n] == '\0')) return true;
  return false;
}

// A device's display, initialised once and kept for the life of the process, as a window
// system connection is: terminating it would unload the driver with every context, and drivers
// keep state of their own across that.
EGLDisplay device_display(EGLDeviceEXT device, int index) {
  static std::mutex mutex;
  static std::map<EGLDeviceEXT, EGLDisplay> displays;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto found = displays.find(device); found != displays.end()) return found->second;
  const auto get_platform_display = extension<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  const EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
  if (display == EGL_NO_DISPLAY) throw egl_error("device " + std::to_string(index) + ": no display (" + egl_code() + ")");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) throw egl_error("device " + std::to_string(index) + ": eglInitialize " + egl_code());
  displays.emplace(device, display);
  return display;
}

class EglBackend final : public HeadlessBackend {
 public:
  // Throws, saying what this device lacked.
  EglBackend(EGLDeviceEXT device, int index, const HeadlessOptions& options) : index_(index) {
    display_ = device_display(device, index);
    create(options);
    const char* vendor = eglQueryString(display_, EGL_VENDOR);
    vendor_ = vendor != nullptr ? vendor : "unknown vendor";
  }
  ~EglBackend() override {
    if (bound()) release_current();
    eglDestroyContext(display_, context_);
    eglDestroySurface(display_, surface_);
  }

  void make_current() override {
    if (!eglMakeCurrent(display_, surface_, surface_, context_)) throw egl_error("eglMakeCurrent " + egl_code());
  }
  bool bound() const override { return eglGetCurrentContext() == context_; }
  void release_current() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }
  gl::GetProcAddress proc_address() const override { return &egl_proc_address; }
  std::string name() const override { return "EGL device " + std::to_string(index_) + " (" + vendor_ + ")"; }

 private:
  void create(const HeadlessOptions& options) {
    const std::string where = "device " + std::to_string(index_) + ": ";
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8,
                                        EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, options.depth_bits,
                                        EGL_STENCIL_SIZE, options.stencil_bits, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint found = 0;
    if (!eglChooseConfig(display_, config_attributes, &config, 1, &found) || found == 0)
      throw egl_error(where + "no RGBA8 pbuffer configuration for desktop OpenGL");
    const EGLint surface_attributes[] = {EGL_WIDTH, options.width, EGL_HEIGHT, options.height, EGL_NONE};
    surface_ = eglCreatePbufferSurface(display_, config, surface_attributes);
    if (surface_ == EGL_NO_SURFACE)
      throw egl_error(where + "no " + std::to_string(options.width) + "x" + std::to_string(options.height) + " pbuffer (" + egl_code() + ")");
    if (!eglBindAPI(EGL_OPENGL_API)) throw egl_error(where + "desktop OpenGL is not offered");
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT) {
      eglDestroySurface(display_, surface_);
      throw egl_error(where + "no OpenGL 3.3 core profile context (" + egl_code() + ")");
    }
  }

  int index_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string vendor_;
};

}  // namespace

std::unique_ptr<HeadlessBackend> make_egl_backend(const HeadlessOptions& options, bool software_too) {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_word(client_extensions, "EGL_EXT_device_enumeration") || !has_word(client_extensions, "EGL_EXT_platform_device"))
    throw egl_error("this EGL cannot enumerate devices (EGL_EXT_device_enumeration and EGL_EXT_platform_device are missing)");
  const auto query_devices = extension<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  const auto query_device_string = extension<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (query_devices == nullptr || !query_devices(16, devices, &count) || count == 0) throw egl_error("no EGL device");
  std::string why;
  for (EGLint i = 0; i < count; ++i) {
    const char* device_extensions = query_device_string != nullptr ? query_device_string(devices[i], EGL_EXTENSIONS) : nullptr;
    if (!software_too && has_word(device_extensions, "EGL_MESA_device_software")) {
      why += "; device " + std::to_string(i) + " is Mesa's software renderer";
      continue;
    }
    try {
      return std::make_unique<EglBackend>(devices[i], i, options);
    } catch (const std::runtime_error& e) {
      why += std::string("; ") + e.what();
    }
  }
  throw egl_error("no device gave a context" + why);
}

}  // namespace sks::platform
