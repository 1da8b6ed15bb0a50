#include "systems/render/presentation_view.hpp"

#include <cmath>

#include "components/gesture.hpp"
#include "components/stroke.hpp"
#include "systems/render/camera_blend.hpp"
#include "systems/render/presentation_hud.hpp"

namespace sks::render {

std::string presentation_hud_text(const ecs::World& world) {
  std::string text = presentation_hud_line(world);
  const ecs::Pool<DrawingHint>* hints = world.find_pool<DrawingHint>();
  if (hints == nullptr) return text;
  for (std::uint32_t pos = 0; pos < hints->size(); ++pos) {
    const DrawingHint& hint = hints->read_at(pos);
    const Stroke* stroke = world.find_read<Stroke>(hints->entities()[pos]);
    if (stroke == nullptr || stroke->finished || !hint.available) continue;
    text += " | drawing: " + hint.name + " (" + std::to_string(std::lround(hint.confidence * 100.0)) + "%)";
  }
  return text;
}

PresentationView::PresentationView(const gl::Api& api, int shadow_map_size) : scene_(api, shadow_map_size), strokes_(api) {}

void PresentationView::before_tick(const ecs::World& world) {
  if (const PresentationCamera* camera = world.read_singleton<PresentationCamera>()) previous_camera_ = *camera;
}

void PresentationView::draw(const ecs::World& world, int framebuffer_width, int framebuffer_height, double between_ticks) {
  SceneRenderOptions options;
  options.canvas = true;
  options.style = initial_style_;
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  if (camera != nullptr && previous_camera_) options.camera = blend_cameras(*previous_camera_, *camera, between_ticks);
  scene_.render(world, framebuffer_width, framebuffer_height, options);
  strokes_.render_over(world, framebuffer_width, framebuffer_height);
  std::string hud = presentation_hud_text(world);
  const DrawingStyle style = shown_style(initial_style_, world.read_singleton<PresentationStyle>());
  if (style != DrawingStyle::shaded) hud += std::string(" | style: ") + style_name(style);
  if (!notice().empty()) hud += " | " + notice();
  scene_.render_hud_line(hud, framebuffer_width, framebuffer_height);
  const std::vector<std::string>& help = shown_help();
  for (std::size_t row = 0; row < help.size(); ++row)
    scene_.render_hud_line(help[row], framebuffer_width, framebuffer_height, static_cast<int>(row + 1));
}

}  // namespace sks::render
