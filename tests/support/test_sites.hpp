#pragma once
// Small presentation sites for rendering tests: boxes, flat squares and a straight-down view.

#include <cstdint>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "components/scene_mesh.hpp"
#include "components/scenery.hpp"
#include "components/viewpoint.hpp"
#include "engine/core/vertex_normals.hpp"
#include "game/presentation/scene/presentation_scene.hpp"

namespace sks::test {

// A box from `lo` to `hi` as a closed mesh (outward faces, counter-clockwise from outside).
inline MeshShape box_shape(glm::vec3 lo, glm::vec3 hi) {
  MeshShape m;
  const auto corner = [&](int c) { return glm::vec3{c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z}; };
  // Each face's corners counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const int c : f) m.positions.push_back(corner(c));
    for (const std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
  }
  m.normals = vertex_normals(m.positions, m.indices);
  return m;
}

// A flat square `half` metres each side of (0, y, 0), facing the sky (or the ground when
// `facing_down`), with texture coordinates that put the image's top-left at its north-west
// corner (-x, -z): seen from straight_down, the image appears as it is stored.
inline MeshShape square_shape(float half, float y = 0.0f, bool facing_down = false) {
  MeshShape m;
  m.positions = {{-half, y, -half}, {-half, y, half}, {half, y, half}, {half, y, -half}};
  m.uvs = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  m.indices = facing_down ? std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2} : std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3};
  m.normals = vertex_normals(m.positions, m.indices);
  return m;
}

// The same, placed where they are.
inline SceneMesh box_mesh(glm::vec3 lo, glm::vec3 hi) { return place_shape(box_shape(lo, hi)); }
inline SceneMesh square_mesh(float half, float y = 0.0f, bool facing_down = false) {
  return place_shape(square_shape(half, y, facing_down));
}

// `shape` in one material, placed where it is.
inline SceneMesh painted(MeshShape shape, const SurfaceMaterial& material) {
  paint_whole(shape, material);
  return place_shape(std::move(shape));
}

// A flat square of ground, `half` metres each side of the origin, facing the sky.
inline game::SceneScenery ground_square(float half, glm::vec4 colour = glm::vec4(1.0f)) {
  MeshShape ground = square_shape(half);
  paint_whole(ground, plain_material(colour));
  return game::SceneScenery{Scenery{0, "ground"}, place_shape(std::move(ground))};
}

// An orthographic view straight down from 100 m, `half` metres each side of the picture's
// centre: north (-z) up the picture, east (+x) to the right.
inline Viewpoint straight_down(float half) {
  Viewpoint above;
  above.orthographic = true;
  above.xmag = above.ymag = half;
  above.position = {0, 100, 0};
  above.orientation = glm::angleAxis(-0.5f * 3.14159265f, glm::vec3(1, 0, 0));
  above.znear = 1.0f;
  above.zfar = 200.0f;
  return above;
}

}  // namespace sks::test
