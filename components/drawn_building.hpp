#pragma once
// On a building the presenter designed in the presentation (issue 20), beside its Building and
// SceneMesh: the footprint it was raised from, as `site add` writes it into a scene's
// `extras.sketchstage.drawn` (docs/scene-format.md), so that saving keeps it and designing again
// starts from it: the top view centred on `at`, the footprint moved so that `origin_pixel` is the
// canvas' centre.

#include <cstdint>
#include <tuple>

#include <glm/vec2.hpp>

#include "components/component_ids.hpp"
#include "components/skeleton.hpp"

namespace sks {

// Building::node of a building no file holds yet: saving adds its mesh node.
inline constexpr std::uint32_t unsaved_node = 0xffffffffu;

struct DrawnBuilding {
  static constexpr std::uint16_t component_id = component_ids::drawn_building;
  static constexpr const char* component_name = "DrawnBuilding";

  Skeleton footprint;               // canvas pixels of its design's top view (a profile's side view)
  double metres_per_pixel = 0.125;
  double height = 30.0;             // metres, before any stretch (a footprint's; a profile has its own)
  glm::dvec2 at{0.0};               // world x and z of the mesh's origin
  glm::dvec2 origin_pixel{0.0};     // the footprint's pixel that stands on it (first its centroid)
  bool profile = false;             // a side profile revolved, not a footprint raised

  static constexpr auto fields() {
    return std::make_tuple(&DrawnBuilding::footprint, &DrawnBuilding::metres_per_pixel, &DrawnBuilding::height, &DrawnBuilding::at,
                           &DrawnBuilding::origin_pixel, &DrawnBuilding::profile);
  }
};

}  // namespace sks
