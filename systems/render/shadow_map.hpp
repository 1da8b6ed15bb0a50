#pragma once
// Square depth textures in layers of one array texture (a layer per shadow cascade) and the
// depth-only framebuffer that renders into one layer at a time, set up for hardware shadow
// comparison (sampler2DArrayShadow with linear filtering: each tap is a 2x2 PCF). Beyond a
// layer's edges everything reads as lit.

#include <GL/glcorearb.h>

#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"

namespace sks::render {

class ShadowMap {
 public:
  // Needs the owning context current, like every later call. Throws std::runtime_error when the
  // framebuffer is incomplete, `size` is not between 16 and 8192 or `layers` not between 1 and 8.
  ShadowMap(const gl::Api& api, int size, int layers);
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  int size() const { return size_; }
  int layers() const { return layers_; }
  GLuint texture() const { return texture_.id(); }  // a GL_TEXTURE_2D_ARRAY

  // Draws into `layer` from here (its framebuffer, its viewport, depth cleared) until end(),
  // which binds again the framebuffer and viewport that were bound at begin().
  void begin(int layer);
  void end();

 private:
  const gl::Api& api_;
  int size_;
  int layers_;
  gfx::Texture texture_;
  gfx::Framebuffer framebuffer_;
  GLint saved_framebuffer_ = 0;
  GLint saved_viewport_[4] = {0, 0, 0, 0};
};

}  // namespace sks::render
