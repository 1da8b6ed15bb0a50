#pragma once
// A multisampled framebuffer (RGBA8 or float colour, 24-bit depth and 8-bit stencil, N samples a pixel)
// that a frame is drawn into and then resolved, each pixel the mean of its samples, into another
// framebuffer: anti-aliased edges where the context's own buffer has one sample a pixel (OSMesa).

#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"

namespace sks::gfx {

class MultisampleTarget {
 public:
  // Needs the owning context current, like every later call. `samples` is clamped to what the
  // driver offers (GL_MAX_SAMPLES). Throws std::runtime_error when the framebuffer is incomplete.
  MultisampleTarget(const gl::Api& api, int width, int height, int samples, GLenum colour_format = GL_RGBA8);
  MultisampleTarget(const MultisampleTarget&) = delete;
  MultisampleTarget& operator=(const MultisampleTarget&) = delete;

  int samples() const { return samples_; }
  // Draws go here until another framebuffer is bound.
  void bind() const;
  // Averages the samples into `framebuffer`'s colour (0: the default one); this target stays bound.
  void resolve_into(GLuint framebuffer) const;

 private:
  const gl::Api& api_;
  int width_;
  int height_;
  int samples_;
  Renderbuffer colour_;
  Renderbuffer depth_;
  Framebuffer framebuffer_;
};

}  // namespace sks::gfx
