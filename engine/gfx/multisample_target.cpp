#include "engine/gfx/multisample_target.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sks::gfx {

namespace {

int offered_samples(const gl::Api& api, int wanted) {
  GLint most = 1;
  api.GetIntegerv(GL_MAX_SAMPLES, &most);
  return std::clamp(wanted, 1, std::max(1, static_cast<int>(most)));
}

}  // namespace

MultisampleTarget::MultisampleTarget(const gl::Api& api, int width, int height, int samples, GLenum colour_format)
    : api_(api), width_(width), height_(height), samples_(offered_samples(api, samples)), colour_(api), depth_(api),
      framebuffer_(api) {
  api_.BindRenderbuffer(GL_RENDERBUFFER, colour_.id());
  api_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, colour_format, width, height);
  api_.BindRenderbuffer(GL_RENDERBUFFER, depth_.id());
  api_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width, height);
  api_.BindRenderbuffer(GL_RENDERBUFFER, 0);
  api_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  api_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_.id());
  api_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  const GLenum status = api_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    api_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    throw std::runtime_error("multisampled framebuffer of " + std::to_string(samples_) + " samples is incomplete (status " +
                             std::to_string(status) + ")");
  }
  gl::check_error(api_, "MultisampleTarget set-up");
}

void MultisampleTarget::bind() const { api_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id()); }

void MultisampleTarget::resolve_into(GLuint framebuffer) const {
  api_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
  api_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  api_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  bind();
  gl::check_error(api_, "MultisampleTarget::resolve_into");
}

}  // namespace sks::gfx
