#include "engine/gfx/software_renderer.hpp"

namespace sks::gfx {

bool is_software_renderer(std::string_view gl_renderer) {
  for (std::string_view software : {"llvmpipe", "softpipe", "swrast"})
    if (gl_renderer.find(software) != std::string_view::npos) return true;
  return false;
}

}  // namespace sks::gfx
