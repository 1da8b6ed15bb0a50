#pragma once
// The presentation's camera, a singleton: where it is now, and the move to a viewpoint (or to a
// design's top view) it may be making (position swung around the site's centre, orientation by
// slerp, eased in and out).
// Looks down its local -z with +y up, as glTF cameras do.

#include <cstdint>
#include <tuple>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "components/component_ids.hpp"

namespace sks {

// Where a camera stands and how it sees: a move's target.
struct CameraPose {
  glm::vec3 position{0.0f};                       // world, metres
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // world rotation (w, x, y, z)
  float yfov = 0.8f;                              // vertical field of view, radians
  float znear = 0.5f;
  float zfar = 2000.0f;

  static constexpr auto fields() {
    return std::make_tuple(&CameraPose::position, &CameraPose::orientation, &CameraPose::yfov, &CameraPose::znear, &CameraPose::zfar);
  }
};

struct PresentationCamera {
  static constexpr std::uint16_t component_id = component_ids::presentation_camera;
  static constexpr const char* component_name = "PresentationCamera";

  glm::vec3 position{0.0f, 30.0f, 120.0f};           // world, metres
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};     // world rotation (w, x, y, z)
  float yfov = 0.8f;                                  // vertical field of view, radians
  float znear = 0.5f;
  float zfar = 2000.0f;

  std::uint32_t viewpoint = 0;  // the viewpoint it is at, or moving to (or left for a design's top view)
  CameraPose target;            // where the current move ends
  // Where the current move started (a viewpoint, or wherever an earlier move was interrupted).
  glm::vec3 from_position{0.0f};
  glm::vec3 orbit_centre{0.0f};  // the site's centre: the move's position swings around it
  glm::quat from_orientation{1.0f, 0.0f, 0.0f, 0.0f};
  float from_yfov = 0.8f;
  bool orbiting = false;           // the presenter is dragging with the right button
  glm::vec2 orbit_from{0.0f};      // canvas pixels where the drag was on the last tick
  std::uint32_t move_tick = 0;   // ticks into the move
  std::uint32_t move_ticks = 0;  // its length; 0: not moving

  bool moving() const { return move_ticks > 0 && move_tick < move_ticks; }

  static constexpr auto fields() {
    return std::make_tuple(&PresentationCamera::position, &PresentationCamera::orientation, &PresentationCamera::yfov,
                           &PresentationCamera::znear, &PresentationCamera::zfar, &PresentationCamera::viewpoint, &PresentationCamera::target,
                           &PresentationCamera::from_position, &PresentationCamera::orbit_centre, &PresentationCamera::from_orientation, &PresentationCamera::from_yfov, &PresentationCamera::orbiting, &PresentationCamera::orbit_from,
                           &PresentationCamera::move_tick, &PresentationCamera::move_ticks);
  }
};

}  // namespace sks
