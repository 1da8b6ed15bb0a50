// glcorearb.h (through gl.hpp) must come before any header that includes GL/gl.h.
#include "engine/platform/headless_backend.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace sks::platform {

namespace {

std::runtime_error osmesa_error(const std::string& what) { return std::runtime_error("headless OpenGL context (OSMesa): " + what); }

// libOSMesa, opened with the first headless context rather than linked: it brings LLVM, whose
// relocations every command would pay for at start, drawing or not.
struct OsmesaLibrary {
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  decltype(&OSMesaGetIntegerv) get_integerv = nullptr;
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetCurrentContext) get_current_context = nullptr;
  std::string error;  // why not, when the functions are null
};

template <class Function>
bool find(void* library, const char* name, Function& out, std::string& error) {
  out = reinterpret_cast<Function>(::dlsym(library, name));
  if (out == nullptr) error = std::string("libOSMesa has no ") + name;
  return out != nullptr;
}

OsmesaLibrary open_osmesa() {
  OsmesaLibrary lib;
  // Never closed: Mesa's driver keeps threads for the life of the process.
  void* library = ::dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = ::dlerror();
    lib.error = std::string("libOSMesa.so.8 could not be loaded (Debian: apt-get install libosmesa6): ") + (why ? why : "no reason given");
    return lib;
  }
  // The first one missing is the error; the rest are not looked for.
  static_cast<void>(find(library, "OSMesaGetProcAddress", lib.get_proc_address, lib.error) &&
                    find(library, "OSMesaGetIntegerv", lib.get_integerv, lib.error) &&
                    find(library, "OSMesaCreateContextAttribs", lib.create_context_attribs, lib.error) &&
                    find(library, "OSMesaDestroyContext", lib.destroy_context, lib.error) &&
                    find(library, "OSMesaMakeCurrent", lib.make_current, lib.error) &&
                    find(library, "OSMesaGetCurrentContext", lib.get_current_context, lib.error));
  return lib;
}

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary lib = open_osmesa();
  if (!lib.error.empty()) throw osmesa_error(lib.error);
  return lib;
}

void* osmesa_proc_address(const char* name) { return reinterpret_cast<void*>(osmesa().get_proc_address(name)); }

class OsmesaBackend final : public HeadlessBackend {
 public:
  explicit OsmesaBackend(const HeadlessOptions& options) : width_(options.width), height_(options.height) {
    GLint max_width = 0;
    GLint max_height = 0;
    osmesa().get_integerv(OSMESA_MAX_WIDTH, &max_width);
    osmesa().get_integerv(OSMESA_MAX_HEIGHT, &max_height);
    if ((max_width > 0 && width_ > max_width) || (max_height > 0 && height_ > max_height))
      throw osmesa_error("invalid framebuffer size " + std::to_string(width_) + "x" + std::to_string(height_) + " (at most " +
                         std::to_string(max_width) + "x" + std::to_string(max_height) + ")");
    const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, options.depth_bits, OSMESA_STENCIL_BITS,
                              options.stencil_bits, OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = osmesa().create_context_attribs(attributes, nullptr);
    if (context_ == nullptr)
      throw osmesa_error("OSMesaCreateContextAttribs could not create an OpenGL 3.3 core profile context (RGBA8, " +
                         std::to_string(options.depth_bits) + "-bit depth, " + std::to_string(options.stencil_bits) + "-bit stencil)");
    buffer_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
  }
  ~OsmesaBackend() override {
    if (bound()) release_current();
    osmesa().destroy_context(context_);
  }

  void make_current() override {
    if (!osmesa().make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw osmesa_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" + std::to_string(height_) + " RGBA8 buffer");
  }
  bool bound() const override { return osmesa().get_current_context() == context_; }
  void release_current() override { osmesa().make_current(nullptr, nullptr, 0, 0, 0); }
  gl::GetProcAddress proc_address() const override { return &osmesa_proc_address; }
  std::string name() const override { return "OSMesa"; }

 private:
  OSMesaContext context_ = nullptr;
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;  // OSMesa renders here; it must not move while the context lives
};

}  // namespace

std::unique_ptr<HeadlessBackend> make_osmesa_backend(const HeadlessOptions& options) { return std::make_unique<OsmesaBackend>(options); }

}  // namespace sks::platform
