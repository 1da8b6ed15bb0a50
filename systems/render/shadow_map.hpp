#pragma once
// A square depth texture and the depth-only framebuffer that renders into it, set up for
// hardware shadow comparison (sampler2DShadow with linear filtering: each tap is a 2x2 PCF).
// Beyond its edges everything reads as lit.

#include <GL/glcorearb.h>

#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"

namespace sks::render {

class ShadowMap {
 public:
  // Needs the owning context current, like every later call. Throws std::runtime_error when the
  // framebuffer is incomplete or `size` is not between 16 and 8192.
  ShadowMap(const gl::Api& api, int size);
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  int size() const { return size_; }
  GLuint texture() const { return texture_.id(); }

  // Draws into the map from here (its framebuffer, its viewport, depth cleared) until end(),
  // which binds again the framebuffer and viewport that were bound at begin().
  void begin();
  void end();

 private:
  const gl::Api& api_;
  int size_;
  gfx::Texture texture_;
  gfx::Framebuffer framebuffer_;
  GLint saved_framebuffer_ = 0;
  GLint saved_viewport_[4] = {0, 0, 0, 0};
};

}  // namespace sks::render
