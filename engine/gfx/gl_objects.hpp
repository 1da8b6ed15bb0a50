#pragma once
// Owning handles for GL buffer, vertex-array, texture and framebuffer objects. Like every GL object they belong to the
// context that was current when they were made, which must be current again when they die.

#include <GL/glcorearb.h>

#include "engine/gfx/gl.hpp"

namespace sks::gfx {

class Buffer {
 public:
  explicit Buffer(const gl::Api& api) : api_(api) { api_.GenBuffers(1, &id_); }
  ~Buffer() { api_.DeleteBuffers(1, &id_); }
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  GLuint id() const { return id_; }

 private:
  const gl::Api& api_;
  GLuint id_ = 0;
};

class VertexArray {
 public:
  explicit VertexArray(const gl::Api& api) : api_(api) { api_.GenVertexArrays(1, &id_); }
  ~VertexArray() { api_.DeleteVertexArrays(1, &id_); }
  VertexArray(const VertexArray&) = delete;
  VertexArray& operator=(const VertexArray&) = delete;
  GLuint id() const { return id_; }

 private:
  const gl::Api& api_;
  GLuint id_ = 0;
};

class Texture {
 public:
  explicit Texture(const gl::Api& api) : api_(api) { api_.GenTextures(1, &id_); }
  ~Texture() { api_.DeleteTextures(1, &id_); }
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;
  GLuint id() const { return id_; }

 private:
  const gl::Api& api_;
  GLuint id_ = 0;
};

class Framebuffer {
 public:
  explicit Framebuffer(const gl::Api& api) : api_(api) { api_.GenFramebuffers(1, &id_); }
  ~Framebuffer() { api_.DeleteFramebuffers(1, &id_); }
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  GLuint id() const { return id_; }

 private:
  const gl::Api& api_;
  GLuint id_ = 0;
};

}  // namespace sks::gfx
