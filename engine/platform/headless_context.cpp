#include "engine/platform/headless_context.hpp"

#include <GL/osmesa.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/gfx/multisample_target.hpp"
#include "engine/gfx/readback.hpp"
#include "engine/platform/current_context.hpp"

namespace sks::platform {

struct HeadlessContext::State final : ContextHandle {
  OSMesaContext context = nullptr;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> buffer;  // OSMesa renders here; it must not move while the context lives
  gl::Api api;
  std::optional<gfx::MultisampleTarget> multisampled;  // drawn into when samples > 1

  void release_current() override { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
};

namespace {

std::runtime_error headless_error(const std::string& what) {
  return std::runtime_error("headless OpenGL context (OSMesa): " + what);
}

void* osmesa_proc_address(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

void check_size(const HeadlessOptions& options) {
  GLint max_width = 0;
  GLint max_height = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
  const bool too_big = (max_width > 0 && options.width > max_width) || (max_height > 0 && options.height > max_height);
  if (options.width <= 0 || options.height <= 0 || too_big)
    throw headless_error("invalid framebuffer size " + std::to_string(options.width) + "x" +
                         std::to_string(options.height) + " (at most " + std::to_string(max_width) + "x" +
                         std::to_string(max_height) + ")");
}

OSMesaContext create_core_context(const HeadlessOptions& options) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            options.depth_bits,
                            OSMESA_STENCIL_BITS,
                            options.stencil_bits,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr)
    throw headless_error("OSMesaCreateContextAttribs could not create an OpenGL 3.3 core profile context "
                         "(RGBA8, " + std::to_string(options.depth_bits) + "-bit depth, " +
                         std::to_string(options.stencil_bits) + "-bit stencil)");
  return context;
}

void require_core_33(const gl::Api& api) {
  GLint major = 0;
  GLint minor = 0;
  GLint profile = 0;
  api.GetIntegerv(GL_MAJOR_VERSION, &major);
  api.GetIntegerv(GL_MINOR_VERSION, &minor);
  api.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  const char* version = reinterpret_cast<const char*>(api.GetString(GL_VERSION));
  if (major * 10 + minor < 33 || (profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0)
    throw headless_error(std::string("got OpenGL ") + (version != nullptr ? version : "(unknown version)") +
                         ", an OpenGL 3.3 core profile is required");
}

}  // namespace

HeadlessContext::HeadlessContext(const HeadlessOptions& options) : state_(std::make_unique<State>()) {
  check_size(options);
  state_->width = options.width;
  state_->height = options.height;
  state_->buffer.resize(static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height) * 4);
  state_->context = create_core_context(options);
  try {
    make_current();
    state_->api = gl::load(&osmesa_proc_address);
    require_core_33(state_->api);
    if (options.samples > 1) {
      state_->multisampled.emplace(state_->api, options.width, options.height, options.samples);
      state_->multisampled->bind();
    }
  } catch (...) {
    destroy();
    throw;
  }
}

HeadlessContext::~HeadlessContext() { destroy(); }

void HeadlessContext::destroy() {
  if (state_->multisampled) {
    // Its GL objects are this context's: delete them with it current, not whichever is.
    try {
      make_current();
    } catch (const std::runtime_error&) {  // then the objects go with the context itself
    }
    state_->multisampled.reset();
  }
  if (OSMesaGetCurrentContext() == state_->context) state_->release_current();
  forget_context(*state_);
  OSMesaDestroyContext(state_->context);
}

void HeadlessContext::make_current() {
  release_other_context(*state_);
  if (!OSMesaMakeCurrent(state_->context, state_->buffer.data(), GL_UNSIGNED_BYTE, state_->width, state_->height))
    throw headless_error("OSMesaMakeCurrent failed for a " + std::to_string(state_->width) + "x" +
                         std::to_string(state_->height) + " RGBA8 buffer");
  record_current_context(*state_, state_->api);
  if (state_->multisampled) state_->multisampled->bind();
}

int HeadlessContext::width() const { return state_->width; }
int HeadlessContext::height() const { return state_->height; }
const gl::Api& HeadlessContext::gl() const { return state_->api; }

gfx::Rgba8Image HeadlessContext::read_pixels() const {
  if (!is_current_context(*state_))
    throw std::logic_error("HeadlessContext::read_pixels: the context is not current; call make_current() first");
  if (!state_->multisampled) return gfx::read_framebuffer_rgba8(state_->api, state_->width, state_->height, GL_BACK);
  state_->multisampled->resolve_into(0);
  state_->api.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gfx::Rgba8Image image = gfx::read_framebuffer_rgba8(state_->api, state_->width, state_->height, GL_BACK);
  state_->multisampled->bind();
  return image;
}

int HeadlessContext::samples() const { return state_->multisampled ? state_->multisampled->samples() : 1; }

}  // namespace sks::platform
