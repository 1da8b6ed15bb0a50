#pragma once
// The `extras` of a building made from a drawn shape (issue 20; docs/scene-format.md): `site add`
// writes it for a studio document, a presentation's save for a footprint designed on the ground.
// `extras.sketchstage.drawn` holds what it was drawn as, so it can be shaped again.

#include <cstdint>
#include <optional>
#include <string>

#include "components/building.hpp"
#include "components/skeleton.hpp"

namespace sks::game {

struct DrawnShape {
  bool profile = false;            // a side profile revolved, or a footprint raised
  double metres_per_pixel = 0.125;
  std::optional<double> height;    // a footprint's, metres
  Skeleton skeleton;               // the shape; its contour follows from it
};

// The node's whole `extras` as JSON text: role building, the importance, the shape drawn, and
// the deformation when it is not at rest.
std::string drawn_building_extras(const DrawnShape& shape, std::uint8_t importance, const BuildingDeformation& deformation);

}  // namespace sks::game
