#pragma once
// What the scene renderer draws for a mesh entity, and the box around all of it: a building's
// DeformedMesh where it has one (world space, same vertex order as its SceneMesh's shape, whose
// indices apply), its SceneMesh's shared shape placed by its transform otherwise.

#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "components/deformed_mesh.hpp"
#include "components/scene_mesh.hpp"
#include "engine/ecs/world.hpp"

namespace sks::render {

struct ShownGeometry {
  std::span<const glm::vec3> positions;  // in the space `transform` takes to the world
  std::span<const glm::vec3> normals;
  glm::mat4 transform{1.0f};               // the SceneMesh's; identity for a DeformedMesh
  const DeformedMesh* deformed = nullptr;  // null: the rest geometry
  glm::vec3 lo{0.0f};                      // the world box around it (lo > hi: no vertices)
  glm::vec3 hi{0.0f};
};

// Throws std::logic_error when a DeformedMesh does not match its SceneMesh's vertex count, or a
// mesh's normals do not match its positions (the systems that fill them must keep them so).
ShownGeometry shown_geometry(const ecs::World& world, ecs::Entity entity, const SceneMesh& mesh);

// A mesh less tall than this is flat (ground, water, courts): single-sided and facing the sky, it
// casts no shadow (the shadow pass draws back faces only), so the shadow map need not cover it.
inline constexpr float flat_mesh_height = 0.5f;

struct SiteBounds {
  glm::vec3 min{0.0f};  // everything drawn, flat meshes included
  glm::vec3 max{0.0f};
  bool empty = true;  // no vertex at all
  glm::vec3 caster_min{0.0f};  // the meshes that can cast a shadow
  glm::vec3 caster_max{0.0f};
  bool no_casters = true;
};

// The axis-aligned boxes around the shown geometry of every SceneMesh entity, and of those that
// are not flat.
SiteBounds site_bounds(const ecs::World& world);

}  // namespace sks::render
