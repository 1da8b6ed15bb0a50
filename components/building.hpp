#pragma once
// A building of the presentation site (seed 001): a mesh node of the scene's glTF, how important
// it is, and the deformation the presenter gave it, as stored in the node's `extras.sketchstage`
// (docs/scene-format.md). Its rest geometry is the SceneMesh on the same entity.

#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "components/component_ids.hpp"

namespace sks {

// The most bumps a building keeps (and a scene file may hold): later inflations merge into them.
inline constexpr std::size_t max_deformation_bumps = 16;

// A radius bump along the height: positive amounts inflate, negative deflate.
struct DeformationBump {
  double height = 0.5;  // centre, 0 (base) to 1 (top) of the building's height
  double extent = 0.2;  // half-width along the height, 0 to 1 of the height
  double amount = 0.0;  // relative radius change at the centre (0.2: 20% wider)

  static constexpr auto fields() {
    return std::make_tuple(&DeformationBump::height, &DeformationBump::extent, &DeformationBump::amount);
  }
  bool operator==(const DeformationBump&) const = default;
};

// Angles in degrees, as in the file; directions and twists are anticlockwise seen from above
// (about +y), a bend direction of 0 leans toward +x and 90 toward -z.
struct BuildingDeformation {
  double stretch = 1.0;            // height scale, 1 = none, below 1 shrinks
  double bend_angle_deg = 0.0;     // how far the top's axis turns from vertical
  double bend_direction_deg = 0.0; // toward which compass direction it bends
  double twist_deg = 0.0;          // the top ring's turn relative to the base
  std::vector<DeformationBump> bumps;

  static constexpr auto fields() {
    return std::make_tuple(&BuildingDeformation::stretch, &BuildingDeformation::bend_angle_deg,
                           &BuildingDeformation::bend_direction_deg, &BuildingDeformation::twist_deg,
                           &BuildingDeformation::bumps);
  }
  bool operator==(const BuildingDeformation&) const = default;
};

struct Building {
  static constexpr std::uint16_t component_id = component_ids::building;
  static constexpr const char* component_name = "Building";

  std::uint32_t node = 0;    // glTF node index, where saving writes the deformation back
  std::string name;
  std::uint8_t importance = 5;  // 1 to 10
  BuildingDeformation deformation;  // the target from the file or the presenter's last edit

  static constexpr auto fields() {
    return std::make_tuple(&Building::node, &Building::name, &Building::importance, &Building::deformation);
  }
};

}  // namespace sks
