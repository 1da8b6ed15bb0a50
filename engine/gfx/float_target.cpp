#include "engine/gfx/float_target.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sks::gfx {

namespace {

void make_texture(const gl::Api& api, GLuint id, GLint internal_format, GLenum format, GLenum type, int width, int height) {
  api.BindTexture(GL_TEXTURE_2D, id);
  api.TexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, type, nullptr);
  api.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  api.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  api.BindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace

FloatTarget::FloatTarget(const gl::Api& api, int width, int height)
    : api_(api), width_(width), height_(height), colour_(api), depth_(api), framebuffer_(api) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw std::runtime_error("float target of " + std::to_string(width) + "x" + std::to_string(height) +
                             ": the size must be 1 to 8192 each way");
  make_texture(api_, colour_.id(), GL_RGBA32F, GL_RGBA, GL_FLOAT, width, height);
  make_texture(api_, depth_.id(), GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, width, height);
  api_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  api_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_.id(), 0);
  api_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_.id(), 0);
  const GLenum status = api_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  api_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("float target: the framebuffer is incomplete (status " + std::to_string(status) + ")");
  gl::check_error(api_, "FloatTarget set-up");
}

void FloatTarget::bind() const { api_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id()); }

RgbaFloatImage FloatTarget::read() const {
  RgbaFloatImage image{width_, height_, std::vector<float>(static_cast<std::size_t>(width_) * height_ * 4)};
  api_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  api_.Finish();
  api_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  api_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  api_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, image.pixels.data());
  gl::check_error(api_, "FloatTarget::read");
  // GL's rows are bottom-up.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int top = 0, bottom = height_ - 1; top < bottom; ++top, --bottom)
    std::swap_ranges(image.pixels.begin() + static_cast<std::ptrdiff_t>(top * row), image.pixels.begin() + static_cast<std::ptrdiff_t>((top + 1) * row),
                     image.pixels.begin() + static_cast<std::ptrdiff_t>(bottom * row));
  return image;
}

}  // namespace sks::gfx
