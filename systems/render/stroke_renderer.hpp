#pragma once
// Draws the World's ink strokes, the studio's contour and overlays, and the pointer onto the 1280x720 canvas, fitted into a
// framebuffer of any size. Reads the World, never writes it; the same World and size give the
// same pixels every time.

#include <memory>
#include <string>
#include <vector>

#include "engine/ecs/world.hpp"
#include "engine/gfx/canvas_fit.hpp"
#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"
#include "engine/gfx/shader_program.hpp"
#include "systems/render/finished_stroke_cache.hpp"
#include "systems/render/hud_line.hpp"
#include "systems/render/render_style.hpp"
#include "systems/render/stroke_geometry.hpp"
#include "systems/render/view.hpp"

namespace sks::render {

// The studio's one-line legend for the tool under the pen (what blue, orange and red do); empty
// where there is no studio tool.
std::string studio_tool_legend(const ecs::World& world);

class StrokeRenderer final : public View {
 public:
  // Uses the GL table of the current context (gl::current()), which must stay current, or be
  // made current again, for every later call and for the destructor. Throws if there is none or
  // a shader does not build.
  StrokeRenderer();
  explicit StrokeRenderer(const gl::Api& api);
  StrokeRenderer(const StrokeRenderer&) = delete;
  StrokeRenderer& operator=(const StrokeRenderer&) = delete;

  // Renders one frame into the current framebuffer of that size (pixels).
  void render(const ecs::World& world, int framebuffer_width, int framebuffer_height);
  // The strokes and the pointer over what the framebuffer holds (the presentation's 3D view),
  // without the paper. Ink composes by GL_MIN, so it shows over anything lighter than itself.
  void render_over(const ecs::World& world, int framebuffer_width, int framebuffer_height);
  // The canvas has nothing that moves between ticks: every frame is the last tick's. The window's
  // notice, if any, goes on a HUD line at the top-left.
  void draw(const ecs::World& world, int framebuffer_width, int framebuffer_height, double) override;

 private:
  struct DrawRange {
    int first = 0;
    int count = 0;
  };
  struct PointerDraw {
    DrawRange range;
    bool eraser = false;
  };
  struct OverlayDraw {
    DrawRange range;
    bool rings = false;
    style::Rgba colour;
  };

  void clear(const gfx::CanvasFit& fit, int framebuffer_width, int framebuffer_height) const;
  void draw_ink(const ecs::World& world, const gfx::CanvasFit& fit, int framebuffer_height);
  // Finished strokes go to the cache (uploaded when it changes); strokes still being drawn are
  // tessellated into the per-frame vertices.
  DrawRange build_strokes(const ecs::World& world, float feather);
  void append_contour_outline(const ecs::World& world, float feather);
  std::vector<OverlayDraw> build_overlay(const ecs::World& world, float feather);
  PointerDraw build_pointer(const ecs::World& world, float feather);
  void upload(const gfx::Buffer& buffer, const std::vector<ShapeVertex>& vertices) const;
  // Capsules compose with GL_MIN (exact unions of ink); rings blend over what is there.
  void draw_capsules(DrawRange range, float feather, style::Rgb colour) const;
  void draw_rings(DrawRange range, float feather, style::Rgba colour) const;

  const gl::Api& api_;
  gfx::ShaderProgram capsule_program_;
  gfx::ShaderProgram ring_program_;
  gfx::VertexArray vertex_array_;
  gfx::Buffer vertex_buffer_;
  std::vector<ShapeVertex> vertices_;  // rebuilt every frame; kept to reuse its memory
  std::unique_ptr<HudLine> notice_line_;  // made for the first notice: most frames have none
  FinishedStrokeCache finished_cache_;
  gfx::VertexArray finished_array_;
  gfx::Buffer finished_buffer_;
};

}  // namespace sks::render
