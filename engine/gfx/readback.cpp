#include "engine/gfx/readback.hpp"

#include <stdexcept>
#include <string>

namespace sks::gfx {

Rgba8Image read_framebuffer_rgba8(const gl::Api& api, int width, int height, GLenum read_buffer) {
  if (width <= 0 || height <= 0)
    throw std::runtime_error("framebuffer read-back: invalid size " + std::to_string(width) + "x" +
                             std::to_string(height));
  Rgba8Image image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) *
                                                            static_cast<std::size_t>(height) * 4)};
  gl::check_error(api, "an earlier call (before framebuffer read-back)");
  api.Finish();
  api.ReadBuffer(read_buffer);
  api.PixelStorei(GL_PACK_ALIGNMENT, 1);
  api.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  gl::check_error(api, "glReadPixels (framebuffer read-back)");
  flip_rows(image.pixels, width, height, 4);
  return image;
}

}  // namespace sks::gfx
