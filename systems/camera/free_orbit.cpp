#include "systems/camera/free_orbit.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "components/ground_design.hpp"
#include "components/presentation_camera.hpp"
#include "engine/core/portable_math.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/quantize.hpp"
#include "systems/camera/quaternion_slerp.hpp"

namespace sks::systems {

namespace {

constexpr double radians_per_pixel = 0.3 * pi / 180.0;
constexpr double lowest = 5.0 * pi / 180.0, highest = 85.0 * pi / 180.0;
constexpr double log_zoom_per_step = -0.10536051565782628;  // ln 0.9: 10 % nearer a step
constexpr std::uint8_t right_button = 1;

glm::dquat about(const glm::dvec3& unit_axis, double angle) {
  const double s = portable_sin(0.5 * angle);
  return {portable_cos(0.5 * angle), unit_axis.x * s, unit_axis.y * s, unit_axis.z * s};
}

// Turns the camera about the centre: yaw about +y, then pitch about its right, the pitch limited
// so that the elevation stays between the bounds.
void orbit(PresentationCamera& c, double yaw, double pitch) {
  const glm::dvec3 centre(c.orbit_centre);
  glm::dvec3 offset = glm::dvec3(c.position) - centre;
  glm::dquat orientation(c.orientation);
  const double horizontal = std::sqrt(offset.x * offset.x + offset.z * offset.z);
  const double elevation = portable_atan2(offset.y, horizontal);
  pitch = std::clamp(elevation + pitch, lowest, highest) - elevation;
  const glm::dquat turn_y = about({0.0, 1.0, 0.0}, yaw);
  offset = camera::rotate(turn_y, offset);
  orientation = turn_y * orientation;
  const glm::dvec3 right = camera::rotate(orientation, {1.0, 0.0, 0.0});
  // A positive pitch raises the camera: a turn about its right by minus the pitch moves the offset up.
  const glm::dquat turn_x = about(glm::normalize(glm::dvec3(right.x, 0.0, right.z)), -pitch);
  offset = camera::rotate(turn_x, offset);
  orientation = turn_x * orientation;
  c.position = glm::vec3(centre + offset);
  c.orientation = glm::quat(orientation);
}

}  // namespace

void orbit_camera(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  // A design's top view stays put: its canvas is the ground the footprint is drawn on.
  if (frame == nullptr || world.read_singleton<PresentationCamera>() == nullptr || world.read_singleton<GroundDesign>() != nullptr) return;
  for (const input::InputEvent& e : frame->events) {
    const glm::vec2 at(input::position_pixels(e.x), input::position_pixels(e.y));
    if (e.kind == input::EventKind::mouse_down && e.button == right_button) {
      PresentationCamera& c = world.singleton<PresentationCamera>();
      c.orbiting = true;
      c.orbit_from = at;
      c.move_ticks = 0;  // the presenter takes the camera: a viewpoint move stops where it is
    } else if (e.kind == input::EventKind::mouse_up && e.button == right_button) {
      if (world.read_singleton<PresentationCamera>()->orbiting) world.singleton<PresentationCamera>().orbiting = false;
    } else if (e.kind == input::EventKind::mouse_move && world.read_singleton<PresentationCamera>()->orbiting) {
      PresentationCamera& c = world.singleton<PresentationCamera>();
      orbit(c, -static_cast<double>(at.x - c.orbit_from.x) * radians_per_pixel, static_cast<double>(at.y - c.orbit_from.y) * radians_per_pixel);
      c.orbit_from = at;
    } else if (e.kind == input::EventKind::scroll && e.y != 0) {
      PresentationCamera& c = world.singleton<PresentationCamera>();
      const double steps = static_cast<double>(e.y) / input::position_scale;
      const double factor = std::clamp(portable_exp(steps * log_zoom_per_step), 0.25, 4.0);
      const glm::dvec3 centre(c.orbit_centre);
      c.position = glm::vec3(centre + (glm::dvec3(c.position) - centre) * factor);
    }
  }
}

}  // namespace sks::systems
