#pragma once
// The rest geometry of a building or a piece of scenery: its glTF node's triangles in world space
// (metres, y up), counter-clockwise from the front, with per-vertex normals, and its material's
// base colour.

#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace sks {

struct SceneMesh {
  static constexpr std::uint16_t component_id = 51;
  static constexpr const char* component_name = "SceneMesh";

  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      // per vertex, unit (engine/core/vertex_normals.hpp)
  std::vector<std::uint32_t> indices;  // three per triangle
  glm::vec4 base_color{1.0f};          // linear RGBA

  std::size_t triangle_count() const { return indices.size() / 3; }

  static constexpr auto fields() {
    return std::make_tuple(&SceneMesh::positions, &SceneMesh::normals, &SceneMesh::indices, &SceneMesh::base_color);
  }
};

}  // namespace sks
