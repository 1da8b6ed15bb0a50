#pragma once
// The `extras` of a building made from a drawn shape (issue 20; docs/scene-format.md): `site add`
// writes it for a studio document, a presentation's save for a footprint designed on the ground.
// `extras.sketchstage.drawn` holds what it was drawn as, so it can be shaped again.

#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "components/building.hpp"
#include "components/skeleton.hpp"
#include "game/presentation/scene/extras_reader.hpp"

namespace sks::game {

struct DrawnShape {
  bool profile = false;            // a side profile revolved, or a footprint raised
  double metres_per_pixel = 0.125;
  std::optional<double> height;    // a footprint's, metres
  Skeleton skeleton;               // the shape; its contour follows from it
  glm::dvec2 origin_pixel{0.0};    // its canvas pixel on the node's origin (a footprint's centroid when first raised)
};

// The node's whole `extras` as JSON text: role building, the importance, the shape drawn, and
// the deformation when it is not at rest.
std::string drawn_building_extras(const DrawnShape& shape, std::uint8_t importance, const BuildingDeformation& deformation);

// `extras_json` (a node's extras) with its `sketchstage.drawn` set to `shape`, other members kept.
std::string with_drawn_shape(const std::string& extras_json, const DrawnShape& shape);

// The `drawn` object at `pointer` (".../extras/sketchstage/drawn"), every value checked.
DrawnShape read_drawn_shape(const ExtrasReader& reader, const nlohmann::ordered_json& drawn, const std::string& pointer);

}  // namespace sks::game
