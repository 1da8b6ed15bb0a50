#pragma once
// One line of text at the top-left of the frame (the presentation's mode and last recognised
// gesture), in the stroke font, dark on a pale panel, scaled with the frame's height; `row` 1, 2,
// ... puts it that many lines further down (a notice, the help).

#include <string_view>
#include <vector>

#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"
#include "engine/gfx/shader_program.hpp"
#include "systems/render/stroke_geometry.hpp"

namespace sks::render {

class HudLine {
 public:
  // Needs the owning context current, like every later call.
  explicit HudLine(const gl::Api& api);
  HudLine(const HudLine&) = delete;
  HudLine& operator=(const HudLine&) = delete;

  // Draws over whatever the current framebuffer of that size holds; empty text draws nothing.
  void render(std::string_view text, int framebuffer_width, int framebuffer_height, int row = 0);

 private:
  const gl::Api& api_;
  gfx::ShaderProgram capsule_program_;
  gfx::VertexArray vertex_array_;
  gfx::Buffer vertex_buffer_;
  std::vector<ShapeVertex> vertices_;
};

}  // namespace sks::render
