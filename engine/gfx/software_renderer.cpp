#include "engine/gfx/software_renderer.hpp"

namespace sks::gfx {

bool is_software_renderer(std::string_view gl_renderer) {
  for (std::string_view software : {"llvmpipe", "softpipe", "swrast"})
    if (gl_renderer.find(software) != std::string_view::npos) return true;
  return false;
}

bool is_software_renderer(const gl::Api& api) {
  const auto* text = reinterpret_cast<const char*>(api.GetString(GL_RENDERER));
  return text != nullptr && is_software_renderer(std::string_view(text));
}

}  // namespace sks::gfx
