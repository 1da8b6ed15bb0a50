#include "systems/presentation/id_buffer.hpp"

#include <gtest/gtest.h>

#include "components/deformed_mesh.hpp"
#include "tests/systems/presentation/presentation_test_support.hpp"

namespace sks::presentation {
namespace {

TEST(IdBuffer, TheNearerBuildingHidesPartOfTheOneBehind) {
  ecs::World world;
  const ecs::Entity back = test::add_box(world, 0, -100, 40, 10, 30);
  const ecs::Entity front = test::add_box(world, 10, -60, 10, 10, 20);
  test::place_camera(world, {0, 10, 0});
  const IdBuffer ids(world);
  ASSERT_EQ(ids.buildings().size(), 2u);
  const BuildingRaster& b = ids.buildings()[0];
  const BuildingRaster& f = ids.buildings()[1];
  EXPECT_EQ(b.entity, back);
  EXPECT_EQ(f.visible, f.covered) << "nothing is in front of the front one";
  EXPECT_LT(b.visible, b.covered);
  EXPECT_GT(b.visible, 0u);
  // The front box's middle is at x = 10 at 60 m; the back one's left part is clear of it.
  const ScreenProjection p(*world.read_singleton<PresentationCamera>());
  EXPECT_EQ(ids.building_at(p.project({10, 10, -60})->pixel), front);
  EXPECT_EQ(ids.building_at(p.project({-15, 10, -100})->pixel), back);
  EXPECT_FALSE(ids.building_at(p.project({-15, 50, -100})->pixel).has_value()) << "sky";
}

TEST(IdBuffer, PicksThroughTheDeformedGeometry) {
  ecs::World world;
  const ecs::Entity e = test::add_box(world, 0, -60, 10, 10, 20);
  test::place_camera(world, {0, 10, 0});
  const ScreenProjection p(*world.read_singleton<PresentationCamera>());
  const glm::dvec2 above = p.project({0, 30, -60})->pixel;
  EXPECT_FALSE(IdBuffer(world).building_at(above).has_value());
  DeformedMesh tall;
  tall.positions = world_positions(world.read<SceneMesh>(e));
  for (glm::vec3& v : tall.positions) v.y *= 2.0f;  // stretched to 40 m
  tall.normals = world_normals(world.read<SceneMesh>(e));
  world.emplace<DeformedMesh>(e, tall);
  EXPECT_EQ(IdBuffer(world).building_at(above), e);
}

TEST(IdBuffer, KeepsEachBuildingsCoverageWhenAskedAndOnlyThen) {
  ecs::World world;
  test::add_box(world, 0, -100, 40, 10, 30);
  test::add_box(world, 10, -60, 10, 10, 20);
  test::place_camera(world, {0, 10, 0});
  const IdBuffer plain(world);
  EXPECT_TRUE(plain.coverage(0).empty());
  const IdBuffer kept(world, 4, true);
  for (std::uint32_t b = 0; b < 2; ++b) {
    EXPECT_EQ(kept.buildings()[b].covered, plain.buildings()[b].covered);
    EXPECT_EQ(kept.buildings()[b].visible, plain.buildings()[b].visible);
    ASSERT_EQ(kept.coverage(b).size(), kept.buildings()[b].covered);
    std::uint64_t nearest = 0;
    for (const std::uint32_t p : kept.coverage(b)) {
      ASSERT_LT(p, static_cast<std::uint32_t>(kept.width() * kept.height()));
      if (kept.at_index(p) == b) ++nearest;
    }
    EXPECT_EQ(nearest, kept.buildings()[b].visible) << "a building is nearest only where it covers";
  }
  EXPECT_TRUE(kept.coverage(2).empty());
}

TEST(IdBuffer, NothingWithoutACamera) {
  ecs::World world;
  test::add_box(world, 0, -60, 10, 10, 20);
  const IdBuffer ids(world);
  EXPECT_EQ(ids.width(), 0);
  EXPECT_FALSE(ids.building_at({640, 360}).has_value());
}

}  // namespace
}  // namespace sks::presentation
