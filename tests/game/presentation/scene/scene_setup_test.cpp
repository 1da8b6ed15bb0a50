#include "game/presentation/scene/scene_setup.hpp"

#include <gtest/gtest.h>

#include "engine/ecs/view.hpp"

namespace sks::game {
namespace {

PresentationScene two_buildings() {
  PresentationScene scene;
  for (std::uint32_t i = 0; i < 2; ++i) {
    SceneBuilding b;
    b.building.node = i;
    b.building.importance = static_cast<std::uint8_t>(3 + i);
    MeshShape shape;
    shape.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    shape.indices = {0, 1, 2};
    b.mesh = place_shape(std::move(shape));
    scene.buildings.push_back(b);
  }
  scene.scenery.push_back({Scenery{2, "ground"}, SceneMesh{}});
  Viewpoint v;
  v.name = "entrance";
  scene.viewpoints.push_back(v);
  scene.sun.intensity = 4.0f;
  return scene;
}

TEST(SceneSetup, PutsEveryPartIntoTheWorld) {
  ecs::World world;
  add_scene_to_world(world, two_buildings());
  int buildings = 0;
  world.view<const Building, const SceneMesh>().each([&](ecs::Entity, const Building& b, const SceneMesh& mesh) {
    EXPECT_EQ(mesh.triangle_count(), 1u);
    buildings += b.importance;
  });
  EXPECT_EQ(buildings, 3 + 4);
  EXPECT_EQ(world.pool<Scenery>().size(), 1u);
  EXPECT_EQ(world.pool<Viewpoint>().size(), 1u);
  ASSERT_NE(world.read_singleton<Sun>(), nullptr);
  EXPECT_EQ(world.read_singleton<Sun>()->intensity, 4.0f);
}

TEST(SceneSetup, TheSameSceneGivesTheSameState) {
  ecs::World a;
  ecs::World b;
  add_scene_to_world(a, two_buildings());
  add_scene_to_world(b, two_buildings());
  EXPECT_EQ(a.state_hash(ecs::HashMode::full).combined, b.state_hash(ecs::HashMode::full).combined);
}

}  // namespace
}  // namespace sks::game
