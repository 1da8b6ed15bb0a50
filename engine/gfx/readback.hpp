#pragma once
// Reading the current framebuffer back to memory, top-down, for screenshots, golden images and tests.

#include <GL/glcorearb.h>

#include "engine/gfx/gl.hpp"
#include "engine/gfx/image.hpp"

namespace sks::gfx {

// Reads width x height RGBA8 pixels from `read_buffer` (GL_BACK, GL_FRONT, ...) of the default
// framebuffer of the current context, waits for rendering to finish first, and flips GL's
// bottom-up rows so that row 0 is the top. Throws std::runtime_error on a GL error.
Rgba8Image read_framebuffer_rgba8(const gl::Api& api, int width, int height, GLenum read_buffer);

}  // namespace sks::gfx
