#include "engine/platform/headless_context.hpp"

#include <optional>
#include <stdexcept>
#include <string>

#include "engine/gfx/multisample_target.hpp"
#include "engine/gfx/readback.hpp"
#include "engine/platform/current_context.hpp"
#include "engine/platform/headless_backend.hpp"

namespace sks::platform {

// The context handle the current-context bookkeeping sees; it releases through the backend.
struct HeadlessContext::State final : ContextHandle {
  std::unique_ptr<HeadlessBackend> backend;
  int width = 0;
  int height = 0;
  gl::Api api;
  std::optional<gfx::MultisampleTarget> multisampled;  // drawn into when samples > 1

  void release_current() override { backend->release_current(); }
};

namespace {

std::unique_ptr<HeadlessBackend> make_backend(const HeadlessOptions& options) {
  if (options.width <= 0 || options.height <= 0)
    throw std::runtime_error("headless OpenGL context: invalid framebuffer size " + std::to_string(options.width) + "x" +
                             std::to_string(options.height));
  switch (options.gl) {
    case HeadlessGl::osmesa: return make_osmesa_backend(options);
    case HeadlessGl::egl: return make_egl_backend(options, true);
    case HeadlessGl::automatic: break;
  }
  try {
    return make_egl_backend(options, false);
  } catch (const std::runtime_error&) {  // no GPU: the software renderer that works everywhere
    return make_osmesa_backend(options);
  }
}

void require_core_33(const gl::Api& api, const std::string& backend) {
  GLint major = 0;
  GLint minor = 0;
  GLint profile = 0;
  api.GetIntegerv(GL_MAJOR_VERSION, &major);
  api.GetIntegerv(GL_MINOR_VERSION, &minor);
  api.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  const char* version = reinterpret_cast<const char*>(api.GetString(GL_VERSION));
  if (major * 10 + minor < 33 || (profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0)
    throw std::runtime_error("headless OpenGL context (" + backend + "): got OpenGL " + (version != nullptr ? version : "(unknown version)") +
                             ", an OpenGL 3.3 core profile is required");
}

}  // namespace

HeadlessContext::HeadlessContext(const HeadlessOptions& options) : state_(std::make_unique<State>()) {
  state_->backend = make_backend(options);
  state_->width = options.width;
  state_->height = options.height;
  try {
    make_current();
    state_->api = gl::load(state_->backend->proc_address());
    require_core_33(state_->api, state_->backend->name());
    record_current_context(*state_, state_->api);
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
  if (state_->backend->bound()) state_->release_current();
  forget_context(*state_);
  state_->backend.reset();
}

void HeadlessContext::make_current() {
  release_other_context(*state_);
  state_->backend->make_current();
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

std::string HeadlessContext::description() const {
  const char* renderer = reinterpret_cast<const char*>(state_->api.GetString(GL_RENDERER));
  return state_->backend->name() + ": " + (renderer != nullptr ? renderer : "unknown renderer");
}

}  // namespace sks::platform
