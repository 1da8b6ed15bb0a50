#pragma once
// Whether a GL draws on the CPU (llvmpipe, softpipe, swrast). Such a rasteriser shades every
// covered pixel of a multisampled frame, hidden or not, so a window there gets one sample unless
// asked for more (engine/platform/glfw_window).

#include <string_view>

namespace sks::gfx {

// From GL_RENDERER's text, as the driver gives it ("llvmpipe (LLVM 15.0.6, 256 bits)").
bool is_software_renderer(std::string_view gl_renderer);

}  // namespace sks::gfx
