#pragma once
// The presentation's design mode (issue 20), a singleton while it lasts: the top view of the
// ground the presenter shapes a new footprint in, with the contour studio's operators on the
// studio's own components (Skeleton, Contour, Tool...), in canvas pixels. Seen straight down, the
// canvas is the ground at one scale: canvas x along world x, canvas y down along world +z (north,
// -z, at the top), as systems/building/raised_mesh.hpp reads a footprint. A designed building
// (components/drawn_building.hpp) selected when the design starts is shaped again: its footprint
// comes back, and raising replaces its rest shape, its deformation applying on top. R makes the
// shape a side profile instead, revolved into a round tower standing where its axis meets the
// ground (systems/building/raised_mesh.hpp).

#include <cstdint>
#include <tuple>

#include <glm/vec2.hpp>

#include "components/component_ids.hpp"
#include "engine/ecs/entity.hpp"

namespace sks {

enum class DesignEnd : std::uint8_t {
  none = 0,   // still designing
  raise = 1,  // raise the footprint into a building and leave
  cancel = 2, // leave, dropping the footprint
};

struct GroundDesign {
  static constexpr std::uint16_t component_id = component_ids::ground_design;
  static constexpr const char* component_name = "GroundDesign";

  glm::dvec2 centre{0.0};         // world x and z under the canvas' centre, metres
  double metres_per_pixel = 0.125;
  std::uint32_t return_viewpoint = 0;  // where the camera goes back to when the design ends
  DesignEnd end = DesignEnd::none;     // asked by the keys, done by the footprint system in the same tick
  ecs::Entity reshaping = ecs::null_entity;  // a designed building whose footprint is shaped again, or none
  bool profile = false;  // the shape is a side profile (canvas y down is height down), revolved into a round tower

  static constexpr auto fields() {
    return std::make_tuple(&GroundDesign::centre, &GroundDesign::metres_per_pixel, &GroundDesign::return_viewpoint,
                           &GroundDesign::end, &GroundDesign::reshaping, &GroundDesign::profile);
  }
};

// The canvas pixel over the design's centre.
inline constexpr glm::dvec2 canvas_centre{640.0, 360.0};

// The ground point (world x, z) under a canvas pixel of the design's top view.
inline glm::dvec2 ground_at(const GroundDesign& design, glm::dvec2 pixel) {
  return design.centre + (pixel - canvas_centre) * design.metres_per_pixel;
}

}  // namespace sks
