#include "systems/render/presentation_hud.hpp"

#include "components/building.hpp"
#include "components/presentation_camera.hpp"
#include "components/presentation_mode.hpp"
#include "components/selected.hpp"
#include "components/stroke.hpp"
#include "components/viewpoint.hpp"

namespace sks::render {

namespace {

// The selected building's name, or nothing when none is.
std::string selected_name(const ecs::World& world) {
  const ecs::Pool<Selected>* selected = world.find_pool<Selected>();
  if (selected == nullptr || selected->empty()) return {};
  const Building* b = world.find_read<Building>(selected->entities().front());
  return b == nullptr ? "?" : b->name;
}

// The viewpoint the camera is at or moving to, by its name in the scene (or its number).
std::string viewpoint_name(const ecs::World& world) {
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  if (camera == nullptr) return {};
  const ecs::Pool<Viewpoint>* viewpoints = world.find_pool<Viewpoint>();
  for (std::uint32_t pos = 0; viewpoints != nullptr && pos < viewpoints->size(); ++pos) {
    const Viewpoint& v = viewpoints->read_at(pos);
    if (v.order == camera->viewpoint) return v.name.empty() ? "viewpoint " + std::to_string(v.order + 1) : v.name;
  }
  return {};
}

bool feedback_is_current(const ecs::World& world, const PresentationMode& mode) {
  if (mode.feedback.empty() || world.tick() >= std::uint64_t{mode.feedback_tick} + feedback_shown_ticks) return false;
  const ecs::Pool<Stroke>* strokes = world.find_pool<Stroke>();
  for (std::uint32_t pos = 0; strokes != nullptr && pos < strokes->size(); ++pos)
    if (!strokes->read_at(pos).finished) return false;
  return true;
}

}  // namespace

std::string presentation_hud_line(const ecs::World& world) {
  const PresentationMode* mode = world.read_singleton<PresentationMode>();
  std::string line = mode == nullptr ? "viewing" : state_name(mode->state);
  if (const std::string selected = selected_name(world); !selected.empty()) line += ": " + selected;
  if (const std::string viewpoint = viewpoint_name(world); !viewpoint.empty()) line += " | at " + viewpoint;
  if (mode != nullptr && feedback_is_current(world, *mode)) line += " | " + mode->feedback;
  return line;
}

}  // namespace sks::render
