#pragma once
// A building's geometry as shown: its SceneMesh's vertices moved by the ShownDeformation, with
// their normals (same count and order as the SceneMesh's positions; its indices apply). World
// space, metres, y up. Rebuilt only when the shown deformation changes.

#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/vec3.hpp>

#include "components/component_ids.hpp"

namespace sks {

struct DeformedMesh {
  static constexpr std::uint16_t component_id = component_ids::deformed_mesh;
  static constexpr const char* component_name = "DeformedMesh";

  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // unit
  std::uint32_t revision = 0;      // counts rebuilds, so that a renderer can tell when to upload again

  static constexpr auto fields() {
    return std::make_tuple(&DeformedMesh::positions, &DeformedMesh::normals, &DeformedMesh::revision);
  }
};

}  // namespace sks
