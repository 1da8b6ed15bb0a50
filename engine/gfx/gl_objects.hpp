#pragma once
// Owning handles for GL buffer, vertex-array, texture and framebuffer objects. Like every GL object
// they belong to the context that was current when they were made, which must be current again
// when they die.

#include <GL/glcorearb.h>

#include "engine/gfx/gl.hpp"

namespace sks::gfx {

// `Kind` says how one object of its kind is made and deleted.
template <class Kind>
class GlObject {
 public:
  explicit GlObject(const gl::Api& api) : api_(api) { Kind::make(api_, id_); }
  ~GlObject() { Kind::remove(api_, id_); }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GLuint id() const { return id_; }

 private:
  const gl::Api& api_;
  GLuint id_ = 0;
};

struct BufferKind {
  static void make(const gl::Api& api, GLuint& id) { api.GenBuffers(1, &id); }
  static void remove(const gl::Api& api, GLuint& id) { api.DeleteBuffers(1, &id); }
};
struct VertexArrayKind {
  static void make(const gl::Api& api, GLuint& id) { api.GenVertexArrays(1, &id); }
  static void remove(const gl::Api& api, GLuint& id) { api.DeleteVertexArrays(1, &id); }
};
struct TextureKind {
  static void make(const gl::Api& api, GLuint& id) { api.GenTextures(1, &id); }
  static void remove(const gl::Api& api, GLuint& id) { api.DeleteTextures(1, &id); }
};
struct FramebufferKind {
  static void make(const gl::Api& api, GLuint& id) { api.GenFramebuffers(1, &id); }
  static void remove(const gl::Api& api, GLuint& id) { api.DeleteFramebuffers(1, &id); }
};

struct RenderbufferKind {
  static void make(const gl::Api& api, GLuint& id) { api.GenRenderbuffers(1, &id); }
  static void remove(const gl::Api& api, GLuint& id) { api.DeleteRenderbuffers(1, &id); }
};

using Buffer = GlObject<BufferKind>;
using VertexArray = GlObject<VertexArrayKind>;
using Texture = GlObject<TextureKind>;
using Framebuffer = GlObject<FramebufferKind>;
using Renderbuffer = GlObject<RenderbufferKind>;

}  // namespace sks::gfx
