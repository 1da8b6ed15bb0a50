#pragma once
// The two ways to a windowless OpenGL context behind HeadlessContext (private to
// engine/platform): OSMesa, which always works (llvmpipe on the CPU), and EGL on a device with no
// display (a GPU server's), each drawing into a buffer of its own that is framebuffer 0.

#include <memory>
#include <string>

#include "engine/gfx/gl.hpp"
#include "engine/platform/current_context.hpp"
#include "engine/platform/headless_context.hpp"

namespace sks::platform {

class HeadlessBackend : public ContextHandle {
 public:
  // Binds the context and its buffer to the calling thread; throws saying why it could not.
  virtual void make_current() = 0;
  // Whether the API itself has this context bound on the calling thread.
  virtual bool bound() const = 0;
  virtual gl::GetProcAddress proc_address() const = 0;
  // "OSMesa" or "EGL device 0 (NVIDIA)".
  virtual std::string name() const = 0;
};

// Throws std::runtime_error naming the step that failed.
std::unique_ptr<HeadlessBackend> make_osmesa_backend(const HeadlessOptions& options);

// On the first EGL device (a GPU; with `software_too`, Mesa's software device as well) that gives
// a 3.3 core context with a pbuffer of the size asked for. Throws std::runtime_error saying what
// EGL lacked on each device tried.
std::unique_ptr<HeadlessBackend> make_egl_backend(const HeadlessOptions& options, bool software_too);

}  // namespace sks::platform
