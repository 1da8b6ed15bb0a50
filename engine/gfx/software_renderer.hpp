#pragma once
// Whether the current GL draws on the CPU (llvmpipe, softpipe, swrast). Such a rasteriser runs
// every fragment's whole shader and pays for every texel it fetches, so the renderer trims what
// a GPU does for free (the window's samples, trilinear filtering).

#include <string_view>

#include "engine/gfx/gl.hpp"

namespace sks::gfx {

// From GL_RENDERER's text, as the driver gives it ("llvmpipe (LLVM 15.0.6, 256 bits)").
bool is_software_renderer(std::string_view gl_renderer);
// Asks the context that `api` belongs to, which must be current.
bool is_software_renderer(const gl::Api& api);

}  // namespace sks::gfx
