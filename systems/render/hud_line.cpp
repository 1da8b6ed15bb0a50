#include "systems/render/hud_line.hpp"

#include <algorithm>
#include <cmath>

#include "systems/render/render_style.hpp"
#include "systems/render/shape_vertex_layout.hpp"
#include "systems/render/stroke_font.hpp"
#include "systems/render/stroke_shaders.hpp"

namespace sks::render {

HudLine::HudLine(const gl::Api& api)
    : api_(api),
      capsule_program_(api, "HUD text", shaders::shape_vertex, shaders::capsule_fragment),
      vertex_array_(api),
      vertex_buffer_(api) {
  bind_shape_vertex_layout(api_, vertex_array_, vertex_buffer_);
  gl::check_error(api_, "HudLine set-up");
}

void HudLine::render(std::string_view text, int framebuffer_width, int framebuffer_height, int row) {
  if (text.empty() || framebuffer_width <= 0 || framebuffer_height <= 0) return;
  const float scale = static_cast<float>(framebuffer_height) / 720.0f;
  const float height = style::hud_text_height * scale;
  const float margin = style::hud_margin * scale;
  const float padding = style::hud_padding * scale;
  // Rows never overlap: each is a whole panel and a margin below the one above.
  const float top = margin + static_cast<float>(row) * (1.2f * height + 2.0f * padding + 0.5f * margin);
  const glm::vec2 origin{margin + padding, top + padding};
  vertices_.clear();
  // At least a framebuffer pixel thick, so small frames keep readable text.
  append_text(text, origin, height, std::max(style::hud_half_width * scale, 0.6f), 1.0f, vertices_);

  // The panel is opaque, so the capsules' GL_MIN composition over it is exact (see stroke_renderer.cpp).
  const int panel_x = static_cast<int>(std::floor(margin));
  const int panel_top = static_cast<int>(std::floor(top));
  const int panel_width = static_cast<int>(std::ceil(text_width(text, height) + 2.0f * padding));
  const int panel_height = static_cast<int>(std::ceil(1.2f * height + 2.0f * padding));
  api_.Disable(GL_DEPTH_TEST);
  api_.Disable(GL_CULL_FACE);
  api_.Viewport(0, 0, framebuffer_width, framebuffer_height);
  api_.Enable(GL_SCISSOR_TEST);
  api_.Scissor(panel_x, framebuffer_height - panel_top - panel_height, panel_width, panel_height);
  api_.ClearColor(style::paper.r, style::paper.g, style::paper.b, 1.0f);
  api_.Clear(GL_COLOR_BUFFER_BIT);
  api_.Disable(GL_SCISSOR_TEST);
  if (vertices_.empty()) return;  // only spaces

  api_.BindVertexArray(vertex_array_.id());
  api_.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_.id());
  api_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(ShapeVertex)), vertices_.data(),
                  GL_STREAM_DRAW);
  api_.Enable(GL_BLEND);
  api_.BlendEquation(GL_MIN);
  capsule_program_.use();
  api_.Uniform2f(capsule_program_.uniform("u_canvas_size"), static_cast<float>(framebuffer_width),
                 static_cast<float>(framebuffer_height));
  api_.Uniform1f(capsule_program_.uniform("u_feather"), 1.0f);
  api_.Uniform3f(capsule_program_.uniform("u_paper"), style::paper.r, style::paper.g, style::paper.b);
  api_.Uniform3f(capsule_program_.uniform("u_ink"), style::ink.r, style::ink.g, style::ink.b);
  api_.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
  api_.BlendEquation(GL_FUNC_ADD);
  api_.Disable(GL_BLEND);
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
  api_.BindVertexArray(0);
  api_.UseProgram(0);
  gl::check_error(api_, "HudLine::render");
}

}  // namespace sks::render
