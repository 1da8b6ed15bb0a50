#pragma once
// Sites made by hand for the presentation tests: boxes as buildings and a camera.

#include <glm/gtc/quaternion.hpp>

#include "components/building.hpp"
#include "components/presentation_camera.hpp"
#include "components/scene_mesh.hpp"
#include "engine/core/vertex_normals.hpp"
#include "engine/ecs/world.hpp"

namespace sks::presentation::test {

// A closed box building standing on y = 0, centred at (x, z).
inline ecs::Entity add_box(ecs::World& world, double x, double z, float width, float depth, float height, std::uint8_t importance = 5) {
  MeshShape mesh;
  for (const float y : {0.0f, height})
    for (const float sz : {-0.5f, 0.5f})
      for (const float sx : {-0.5f, 0.5f}) mesh.positions.push_back({static_cast<float>(x) + sx * width, y, static_cast<float>(z) + sz * depth});
  // Corners: bit 0 +x, bit 1 +z, bit 2 top. Counter-clockwise from outside.
  mesh.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
  mesh.normals = vertex_normals(mesh.positions, mesh.indices);
  const ecs::Entity e = world.create();
  Building b;
  b.importance = importance;
  world.emplace<Building>(e, b);
  world.emplace<SceneMesh>(e, place_shape(std::move(mesh)));
  return e;
}

// The camera at `eye` looking along -z (no turn), 0.8 rad vertical field of view.
inline void place_camera(ecs::World& world, glm::vec3 eye) {
  PresentationCamera& c = world.singleton<PresentationCamera>();
  c.position = eye;
  c.orientation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  c.yfov = 0.8f;
  c.znear = 0.5f;
}

}  // namespace sks::presentation::test
