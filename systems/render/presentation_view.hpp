#pragma once
// One frame of a presentation as the presenter sees it: the site from the camera (between the
// last two ticks' poses), in the 1280x720 canvas fitted into the framebuffer, so that what the pen
// touches is what the simulation picks; the strokes being drawn over it; the HUD line with the
// state, the last stroke's effect and, while drawing, the gesture recognised so far, and the
// drawing style where it is not the shaded one.

#include <optional>
#include <string>

#include "components/presentation_camera.hpp"
#include "engine/gfx/gl.hpp"
#include "systems/render/scene_renderer.hpp"
#include "systems/render/stroke_renderer.hpp"
#include "systems/render/view.hpp"

namespace sks::render {

// presentation_hud_line(), and while a stroke is drawn the gesture it looks like so far.
std::string presentation_hud_text(const ecs::World& world);

class PresentationView final : public View {
 public:
  // Needs the owning context current, like every later call.
  explicit PresentationView(const gl::Api& api, int shadow_map_size = SceneRenderer::default_shadow_map_size);

  void before_tick(const ecs::World& world) override;
  void draw(const ecs::World& world, int framebuffer_width, int framebuffer_height, double between_ticks) override;

  SceneRenderer& scene() { return scene_; }
  // The style the session starts in (--style); V presses move it on.
  void set_initial_style(DrawingStyle style) { initial_style_ = style; }

 private:
  SceneRenderer scene_;
  StrokeRenderer strokes_;
  std::optional<PresentationCamera> previous_camera_;  // as the tick before the last one left it
  DrawingStyle initial_style_ = DrawingStyle::shaded;
};

}  // namespace sks::render
