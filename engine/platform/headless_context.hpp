#pragma once
// An OpenGL 3.3+ core context with no window, rendering into a buffer of its own: OSMesa
// (llvmpipe), which works on any machine, display or GPU or not, and gives the same pixels on
// every one (golden images and every GL test use it); or EGL on a device, a GPU server's with no
// display.

#include <memory>
#include <string>

#include "engine/gfx/gl.hpp"
#include "engine/gfx/image.hpp"

namespace sks::platform {

// auto: EGL on a GPU where there is one, OSMesa otherwise; egl: EGL on the first device that
// works (Mesa's software one too); osmesa: OSMesa.
enum class HeadlessGl { automatic, egl, osmesa };

struct HeadlessOptions {
  int width = 1280;
  int height = 720;
  int depth_bits = 24;
  int stencil_bits = 8;
  // Samples a pixel: above 1, frames are drawn into a multisampled framebuffer (bound whenever
  // the context is made current) and resolved when read; tests that count exact pixels keep 1.
  int samples = 1;
  HeadlessGl gl = HeadlessGl::osmesa;
};

class HeadlessContext {
 public:
  // Creates the context, makes it current on this thread and loads its GL table.
  // Throws std::runtime_error saying which step failed (size, context creation, make-current,
  // GL version or a missing entry point).
  explicit HeadlessContext(const HeadlessOptions& options = {});
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // Makes this context current on the calling thread and installs its table as gl::current().
  void make_current();

  int width() const;
  int height() const;
  const gl::Api& gl() const;

  // The framebuffer as top-down RGBA8, after all drawing so far has finished (resolved from the
  // samples where there are several).
  gfx::Rgba8Image read_pixels() const;
  // The samples a pixel the frames are drawn with (the driver may offer fewer than asked).
  int samples() const;
  // Which way it was made and the GL renderer: "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string description() const;

 private:
  void destroy();

  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sks::platform
