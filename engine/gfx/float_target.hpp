#pragma once
// An off-screen framebuffer of 32-bit float RGBA with a depth buffer, for pictures kept in linear
// light (OpenEXR) rather than the 8-bit sRGB of the default framebuffer.

#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"
#include "engine/gfx/image.hpp"

namespace sks::gfx {

class FloatTarget {
 public:
  // Needs the owning context current, like every later call. Throws std::runtime_error when the
  // size is out of 1..8192 or the framebuffer is incomplete.
  FloatTarget(const gl::Api& api, int width, int height);
  FloatTarget(const FloatTarget&) = delete;
  FloatTarget& operator=(const FloatTarget&) = delete;

  // Draws go here until another framebuffer is bound (0: the default one).
  void bind() const;
  // For a multisampled target to resolve into.
  GLuint framebuffer() const { return framebuffer_.id(); }
  // The pixels, top-down, after all drawing so far has finished.
  RgbaFloatImage read() const;

 private:
  const gl::Api& api_;
  int width_;
  int height_;
  Texture colour_;
  Texture depth_;
  Framebuffer framebuffer_;
};

}  // namespace sks::gfx
