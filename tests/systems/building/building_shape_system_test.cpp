#include "systems/building/building_shape_system.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "components/building.hpp"
#include "components/deformed_mesh.hpp"
#include "components/scene_mesh.hpp"
#include "components/shown_deformation.hpp"
#include "engine/core/vertex_normals.hpp"
#include "tests/systems/building/building_test_support.hpp"

namespace sks::systems {
namespace {

// A 40 m tower of rings, as a mesh of points (the system needs no triangles to deform).
ecs::Entity add_tower(ecs::World& world, const BuildingDeformation& deformation) {
  const ecs::Entity e = world.create();
  Building b;
  b.name = "tower";
  b.deformation = deformation;
  world.emplace<Building>(e, b);
  MeshShape shape;
  shape.positions = building::test::box_rings(8.0f, 8.0f, 40.0f, 10);
  shape.normals.assign(shape.positions.size(), glm::vec3(1, 0, 0));
  world.emplace<SceneMesh>(e, place_shape(std::move(shape)));
  return e;
}

TEST(BuildingShapeSystem, ABuildingAppearsAsItsFileLeftIt) {
  ecs::World world;
  BuildingDeformation d;
  d.stretch = 2.0;
  const ecs::Entity e = add_tower(world, d);
  shape_buildings(world);
  ASSERT_TRUE(world.has<DeformedMesh>(e));
  EXPECT_EQ(world.read<ShownDeformation>(e).deformation, d);
  const DeformedMesh& mesh = world.read<DeformedMesh>(e);
  EXPECT_FLOAT_EQ(mesh.positions.back().y, 80.0f);
  EXPECT_EQ(mesh.revision, 1u);
}

TEST(BuildingShapeSystem, ANewTargetAnimatesAndThenTheMeshRests) {
  ecs::World world;
  const ecs::Entity e = add_tower(world, {});
  shape_buildings(world);
  world.find<Building>(e)->deformation.twist_deg = 90.0;
  shape_buildings(world);
  const double first = world.read<ShownDeformation>(e).deformation.twist_deg;
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 20.0);
  int ticks = 1;
  while (world.read<ShownDeformation>(e).deformation.twist_deg != 90.0 && ticks < 1000) {
    shape_buildings(world);
    ++ticks;
  }
  EXPECT_LT(ticks, 120);
  const std::uint32_t revision = world.read<DeformedMesh>(e).revision;
  const std::uint64_t hash = world.state_hash().combined;
  for (int i = 0; i < 5; ++i) shape_buildings(world);
  EXPECT_EQ(world.read<DeformedMesh>(e).revision, revision) << "at rest nothing is rebuilt";
  EXPECT_EQ(world.state_hash().combined, hash);
}

TEST(BuildingShapeSystem, UndeformedItHoldsNoGeometryOfItsOwn) {
  ecs::World world;
  const ecs::Entity e = add_tower(world, {});
  shape_buildings(world);
  EXPECT_FALSE(world.has<DeformedMesh>(e)) << "drawn as its shared shape";
  world.find<Building>(e)->deformation.stretch = 1.5;
  shape_buildings(world);
  EXPECT_TRUE(world.has<DeformedMesh>(e));
  world.find<Building>(e)->deformation = {};
  for (int i = 0; i < 200 && world.has<DeformedMesh>(e); ++i) shape_buildings(world);
  EXPECT_FALSE(world.has<DeformedMesh>(e)) << "back at rest, its copy is dropped";
}

TEST(BuildingShapeSystem, APlacedShapeIsDeformedWhereItStands) {
  ecs::World world;
  BuildingDeformation d;
  d.stretch = 2.0;
  const ecs::Entity e = add_tower(world, d);
  SceneMesh& mesh = world.get<SceneMesh>(e);
  mesh = place_shape(mesh.shape, glm::translate(glm::mat4(1.0f), glm::vec3(100, 3, 0)));
  shape_buildings(world);
  const DeformedMesh& deformed = world.read<DeformedMesh>(e);
  EXPECT_FLOAT_EQ(deformed.positions.back().y, 83.0f) << "stretched from its base, 3 m up";
  EXPECT_GT(deformed.positions.back().x, 90.0f);
}

TEST(BuildingShapeSystem, TheSameEditsGiveTheSameState) {
  ecs::World a, b;
  for (ecs::World* w : {&a, &b}) {
    const ecs::Entity e = add_tower(*w, {});
    shape_buildings(*w);
    w->find<Building>(e)->deformation.bend_angle_deg = 25.0;
    w->find<Building>(e)->deformation.bumps = {{0.5, 0.2, 0.3}};
    for (int i = 0; i < 30; ++i) shape_buildings(*w);
  }
  EXPECT_EQ(a.state_hash().combined, b.state_hash().combined);
}

}  // namespace
}  // namespace sks::systems
