#include "systems/render/shadow_map.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sks::render {

ShadowMap::ShadowMap(const gl::Api& api, int size, int layers)
    : api_(api), size_(size), layers_(layers), texture_(api), framebuffer_(api) {
  if (size < 16 || size > 8192)
    throw std::runtime_error("shadow map size " + std::to_string(size) + " is not between 16 and 8192");
  if (layers < 1 || layers > 8) throw std::runtime_error("shadow map layers " + std::to_string(layers) + " is not between 1 and 8");
  api_.BindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
  api_.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT24, size, size, layers, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT,
                  nullptr);
  api_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  api_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  api_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  api_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float far_depth[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  api_.TexParameterfv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BORDER_COLOR, far_depth);
  api_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  api_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  api_.BindTexture(GL_TEXTURE_2D_ARRAY, 0);

  GLint previous = 0;
  api_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  api_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  api_.FramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.id(), 0, 0);
  api_.DrawBuffer(GL_NONE);
  api_.ReadBuffer(GL_NONE);
  const GLenum status = api_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  api_.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("shadow map: the depth-only framebuffer is incomplete (status " + std::to_string(status) + ")");
  gl::check_error(api_, "ShadowMap set-up");
}

void ShadowMap::begin(int layer) {
  api_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &saved_framebuffer_);
  api_.GetIntegerv(GL_VIEWPORT, saved_viewport_);
  api_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  api_.FramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.id(), 0, std::clamp(layer, 0, layers_ - 1));
  api_.Viewport(0, 0, size_, size_);
  api_.DepthMask(GL_TRUE);
  api_.Clear(GL_DEPTH_BUFFER_BIT);
}

void ShadowMap::end() {
  api_.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(saved_framebuffer_));
  api_.Viewport(saved_viewport_[0], saved_viewport_[1], saved_viewport_[2], saved_viewport_[3]);
}

}  // namespace sks::render
