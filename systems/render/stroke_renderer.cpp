#include "systems/render/stroke_renderer.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "components/contour.hpp"
#include "components/pointer.hpp"
#include "components/tool.hpp"
#include "engine/input/event.hpp"
#include "systems/render/render_style.hpp"
#include "systems/render/shape_vertex_layout.hpp"
#include "systems/render/stroke_shaders.hpp"
#include "systems/render/studio_overlay.hpp"

namespace sks::render {

std::string studio_tool_legend(const ecs::World& world) {
  const Tool* tool = world.read_singleton<Tool>();
  if (tool == nullptr) return {};
  switch (tool->op()) {
    case StrokeOperator::structuring: return "blue: a stroke from here grows a branch   (H: keys and gestures)";
    case StrokeOperator::posturing: return "orange: a stroke from here bends this part   (H: keys and gestures)";
    case StrokeOperator::removal: return "red: a stroke from here carves the shape   (H: keys and gestures)";
    default: return {};
  }
}

namespace {

bool pointer_is_shown(const PointerState& pointer) { return pointer.in_range || !pointer.from_pen; }

}  // namespace

StrokeRenderer::StrokeRenderer() : StrokeRenderer(gl::current()) {}

StrokeRenderer::StrokeRenderer(const gl::Api& api)
    : api_(api),
      capsule_program_(api, "stroke capsules", shaders::shape_vertex, shaders::capsule_fragment),
      ring_program_(api, "pointer ring", shaders::shape_vertex, shaders::ring_fragment),
      vertex_array_(api),
      vertex_buffer_(api),
      finished_array_(api),
      finished_buffer_(api) {
  bind_shape_vertex_layout(api_, vertex_array_, vertex_buffer_);
  bind_shape_vertex_layout(api_, finished_array_, finished_buffer_);
  gl::check_error(api_, "StrokeRenderer set-up");
}

void StrokeRenderer::render(const ecs::World& world, int framebuffer_width, int framebuffer_height) {
  const gfx::CanvasFit fit = gfx::fit_canvas(framebuffer_width, framebuffer_height);
  if (fit.width <= 0 || fit.height <= 0) return;  // a minimised window has nothing to draw into
  clear(fit, framebuffer_width, framebuffer_height);
  draw_ink(world, fit, framebuffer_height);
}

void StrokeRenderer::draw(const ecs::World& world, int framebuffer_width, int framebuffer_height, double) {
  render(world, framebuffer_width, framebuffer_height);
  std::vector<std::string> lines;
  if (in_live_window())
    if (std::string legend = studio_tool_legend(world); !legend.empty()) lines.push_back(std::move(legend));
  if (!notice().empty()) lines.push_back(notice());
  lines.insert(lines.end(), shown_help().begin(), shown_help().end());
  if (lines.empty()) return;
  if (!notice_line_) notice_line_ = std::make_unique<HudLine>(api_);
  for (std::size_t row = 0; row < lines.size(); ++row)
    notice_line_->render(lines[row], framebuffer_width, framebuffer_height, static_cast<int>(row));
}

void StrokeRenderer::render_over(const ecs::World& world, int framebuffer_width, int framebuffer_height) {
  const gfx::CanvasFit fit = gfx::fit_canvas(framebuffer_width, framebuffer_height);
  if (fit.width <= 0 || fit.height <= 0) return;
  draw_ink(world, fit, framebuffer_height);
}

void StrokeRenderer::draw_ink(const ecs::World& world, const gfx::CanvasFit& fit, int framebuffer_height) {
  // Canvas pixels per framebuffer pixel: edges fade over one framebuffer pixel at any scale.
  const float feather = static_cast<float>(gfx::canvas_width) / static_cast<float>(fit.width);
  api_.Disable(GL_DEPTH_TEST);
  api_.Disable(GL_CULL_FACE);
  vertices_.clear();
  const DrawRange strokes = build_strokes(world, feather);
  const std::vector<OverlayDraw> overlay = build_overlay(world, feather);
  const PointerDraw pointer = build_pointer(world, feather);
  const int finished_count = static_cast<int>(finished_cache_.vertices().size());
  if (vertices_.empty() && finished_count == 0) return;

  api_.Viewport(fit.x, framebuffer_height - fit.y - fit.height, fit.width, fit.height);
  // GL_MIN blending composes in any order, so the cached strokes may go first.
  api_.BindVertexArray(finished_array_.id());
  draw_capsules({0, finished_count}, feather, style::ink);
  api_.BindVertexArray(vertex_array_.id());
  upload(vertex_buffer_, vertices_);
  draw_capsules(strokes, feather, style::ink);
  for (const OverlayDraw& o : overlay) {
    if (o.rings) draw_rings(o.range, feather, o.colour);
    else draw_capsules(o.range, feather, {o.colour.r, o.colour.g, o.colour.b});
  }
  draw_rings(pointer.range, feather, pointer.eraser ? style::eraser_ring : style::pointer_ring);
  api_.BindVertexArray(0);
  api_.UseProgram(0);
  api_.Disable(GL_BLEND);
  gl::check_error(api_, "StrokeRenderer::render");
}

void StrokeRenderer::clear(const gfx::CanvasFit& fit, int framebuffer_width, int framebuffer_height) const {
  api_.Disable(GL_DEPTH_TEST);
  api_.Disable(GL_CULL_FACE);
  api_.Disable(GL_BLEND);
  api_.Viewport(0, 0, framebuffer_width, framebuffer_height);
  api_.ClearColor(style::letterbox.r, style::letterbox.g, style::letterbox.b, 1.0f);
  api_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  api_.Enable(GL_SCISSOR_TEST);
  api_.Scissor(fit.x, framebuffer_height - fit.y - fit.height, fit.width, fit.height);
  api_.ClearColor(style::paper.r, style::paper.g, style::paper.b, 1.0f);
  api_.Clear(GL_COLOR_BUFFER_BIT);
  api_.Disable(GL_SCISSOR_TEST);
}

StrokeRenderer::DrawRange StrokeRenderer::build_strokes(const ecs::World& world, float feather) {
  const int first = static_cast<int>(vertices_.size());
  // Subdivide finer when the canvas is magnified, so curves stay smooth on large framebuffers.
  const float max_step = std::clamp(2.0f * feather, 0.5f, 4.0f);
  std::vector<const Stroke*> finished;
  for (const Stroke* stroke : visible_ink_strokes(world)) {
    if (stroke->finished) finished.push_back(stroke);
    else append_capsule_quads(smooth_centre_line(*stroke, max_step), feather, vertices_);
  }
  if (finished_cache_.update(finished, feather, max_step)) upload(finished_buffer_, finished_cache_.vertices());
  append_contour_outline(world, feather);
  return {first, static_cast<int>(vertices_.size()) - first};
}

// The contour studio's shape, drawn as its outline in ink (closed loops of capsules).
void StrokeRenderer::append_contour_outline(const ecs::World& world, float feather) {
  const Contour* contour = world.read_singleton<Contour>();
  if (contour == nullptr) return;
  std::vector<CentrePoint> line;
  for (const ContourLoop& loop : contour->loops) {
    if (loop.points.size() < 2) continue;
    line.clear();
    for (const glm::vec2& p : loop.points) line.push_back({p, style::contour_half_width});
    line.push_back(line.front());
    append_capsule_quads(line, feather, vertices_);
  }
}

std::vector<StrokeRenderer::OverlayDraw> StrokeRenderer::build_overlay(const ecs::World& world, float feather) {
  std::vector<OverlayDraw> draws;
  for (const OverlayBatch& batch : build_studio_overlay(world, feather)) {
    const int first = static_cast<int>(vertices_.size());
    vertices_.insert(vertices_.end(), batch.vertices.begin(), batch.vertices.end());
    draws.push_back({{first, static_cast<int>(batch.vertices.size())}, batch.rings, batch.colour});
  }
  return draws;
}

StrokeRenderer::PointerDraw StrokeRenderer::build_pointer(const ecs::World& world, float feather) {
  const int first = static_cast<int>(vertices_.size());
  const PointerState* pointer = world.read_singleton<PointerState>();
  if (pointer == nullptr || !pointer_is_shown(*pointer))
    return {{first, static_cast<int>(vertices_.size()) - first}, false};
  const bool eraser = (pointer->pen_flags & input::pen_flag::eraser) != 0;
  const float radius = eraser ? style::eraser_ring_radius : style::pointer_ring_radius;
  // At least one framebuffer pixel thick, or a shrunken canvas would lose the ring.
  const float half_thickness = std::max(style::ring_half_thickness, 0.5f * feather);
  append_ring_quad(pointer->position, radius, half_thickness, feather, vertices_);
  return {{first, static_cast<int>(vertices_.size()) - first}, eraser};
}

void StrokeRenderer::upload(const gfx::Buffer& buffer, const std::vector<ShapeVertex>& vertices) const {
  api_.BindBuffer(GL_ARRAY_BUFFER, buffer.id());
  api_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(ShapeVertex)), vertices.data(),
                  GL_STREAM_DRAW);
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
}

void StrokeRenderer::draw_capsules(DrawRange range, float feather, style::Rgb colour) const {
  if (range.count == 0) return;
  // Each fragment is paper moved towards ink by its coverage; keeping the darker of it and the
  // framebuffer gives the union of all the overlapping quads exactly, in any order, where
  // ordinary alpha blending would darken every join and every self-crossing at the edges.
  api_.Enable(GL_BLEND);
  api_.BlendEquation(GL_MIN);
  capsule_program_.use();
  api_.Uniform2f(capsule_program_.uniform("u_canvas_size"), static_cast<float>(gfx::canvas_width),
                 static_cast<float>(gfx::canvas_height));
  api_.Uniform1f(capsule_program_.uniform("u_feather"), feather);
  api_.Uniform3f(capsule_program_.uniform("u_paper"), style::paper.r, style::paper.g, style::paper.b);
  api_.Uniform3f(capsule_program_.uniform("u_ink"), colour.r, colour.g, colour.b);
  api_.DrawArrays(GL_TRIANGLES, range.first, range.count);
}

void StrokeRenderer::draw_rings(DrawRange range, float feather, style::Rgba colour) const {
  if (range.count == 0) return;
  api_.Enable(GL_BLEND);
  api_.BlendEquation(GL_FUNC_ADD);
  // Alpha accumulates as "over" too, so the framebuffer stays opaque for read-back.
  api_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  ring_program_.use();
  api_.Uniform2f(ring_program_.uniform("u_canvas_size"), static_cast<float>(gfx::canvas_width),
                 static_cast<float>(gfx::canvas_height));
  api_.Uniform1f(ring_program_.uniform("u_feather"), feather);
  api_.Uniform4f(ring_program_.uniform("u_colour"), colour.r, colour.g, colour.b, colour.a);
  api_.DrawArrays(GL_TRIANGLES, range.first, range.count);
}

}  // namespace sks::render
