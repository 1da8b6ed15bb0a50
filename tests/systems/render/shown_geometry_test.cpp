#include "systems/render/shown_geometry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace sks::render {
namespace {

SceneMesh triangle(float x) {
  MeshShape mesh;
  mesh.positions = {{x, 0, 0}, {x + 1, 0, 0}, {x, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.indices = {0, 1, 2};
  return place_shape(std::move(mesh));
}

TEST(ShownGeometry, TheDeformedMeshWhereThereIsOne) {
  ecs::World world;
  const ecs::Entity a = world.create();
  world.emplace<SceneMesh>(a, triangle(0));
  EXPECT_EQ(shown_geometry(world, a, world.read<SceneMesh>(a)).deformed, nullptr);
  world.emplace<DeformedMesh>(a, DeformedMesh{{{0, 0, 0}, {1, 0, 0}, {0, 7, 0}}, triangle(0).geometry().normals, 3});
  const ShownGeometry shown = shown_geometry(world, a, world.read<SceneMesh>(a));
  ASSERT_NE(shown.deformed, nullptr);
  EXPECT_EQ(shown.positions[2], glm::vec3(0, 7, 0));
}

TEST(ShownGeometry, AMismatchedDeformedMeshIsAProgrammingError) {
  ecs::World world;
  const ecs::Entity a = world.create();
  world.emplace<SceneMesh>(a, triangle(0));
  world.emplace<DeformedMesh>(a, DeformedMesh{{{0, 0, 0}}, {{0, 1, 0}}, 1});
  EXPECT_THROW(shown_geometry(world, a, world.read<SceneMesh>(a)), std::logic_error);
}

TEST(SiteBounds, SpanTheShownGeometryOfEveryMesh) {
  ecs::World world;
  EXPECT_TRUE(site_bounds(world).empty);
  const ecs::Entity a = world.create();
  world.emplace<SceneMesh>(a, triangle(0));
  world.emplace<SceneMesh>(world.create(), triangle(-5));
  SiteBounds bounds = site_bounds(world);
  EXPECT_FALSE(bounds.empty);
  EXPECT_EQ(bounds.min, glm::vec3(-5, 0, 0));
  EXPECT_EQ(bounds.max, glm::vec3(1, 1, 0));
  world.emplace<DeformedMesh>(a, DeformedMesh{{{0, 0, 0}, {1, 0, 0}, {0, 9, 0}}, triangle(0).geometry().normals, 1});
  EXPECT_EQ(site_bounds(world).max, glm::vec3(1, 9, 0)) << "a stretched building raises the box";
}

TEST(SiteBounds, FlatMeshesAreInTheBoxButNotAmongTheCasters) {
  ecs::World world;
  MeshShape ground;
  ground.positions = {{-100, 0, -100}, {100, 0, -100}, {100, 0.1f, 100}};
  ground.normals.assign(3, {0, 1, 0});
  world.emplace<SceneMesh>(world.create(), place_shape(std::move(ground)));
  SiteBounds bounds = site_bounds(world);
  EXPECT_FALSE(bounds.empty);
  EXPECT_TRUE(bounds.no_casters);
  world.emplace<SceneMesh>(world.create(), triangle(-5));
  bounds = site_bounds(world);
  EXPECT_FALSE(bounds.no_casters);
  EXPECT_EQ(bounds.caster_min, glm::vec3(-5, 0, 0));
  EXPECT_EQ(bounds.caster_max, glm::vec3(-4, 1, 0));
  EXPECT_EQ(bounds.min, glm::vec3(-100, 0, -100));
}

}  // namespace
}  // namespace sks::render
