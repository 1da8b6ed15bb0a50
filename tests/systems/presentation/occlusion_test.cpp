#include "systems/presentation/occlusion.hpp"

#include <gtest/gtest.h>

#include "tests/systems/presentation/presentation_test_support.hpp"

namespace sks::presentation {
namespace {

TEST(Occlusion, TheFrontBoxHidesPartOfTheBackOneAndNothingHidesIt) {
  ecs::World world;
  const ecs::Entity back = test::add_box(world, 0, -100, 40, 10, 30, 9);
  const ecs::Entity front = test::add_box(world, 0, -60, 10, 10, 20, 1);
  test::place_camera(world, {0, 10, 0});
  const OcclusionMeasure m = measure_occlusion(world);
  ASSERT_EQ(m.buildings.size(), 2u);
  EXPECT_EQ(m.buildings[0].entity, back);
  EXPECT_EQ(m.buildings[1].entity, front);
  EXPECT_EQ(m.buildings[1].hidden, 0.0);
  const double hidden = m.buildings[0].hidden;
  EXPECT_GT(hidden, 0.05);
  EXPECT_LT(hidden, 0.9);
  // With two buildings, all of the back one's hidden pixels are the front one's doing.
  EXPECT_DOUBLE_EQ(m.occlusion(1, 0), hidden);
  EXPECT_EQ(m.occlusion(0, 1), 0.0);
  EXPECT_EQ(m.occlusion(0, 0), 0.0);
  EXPECT_NEAR(m.buildings[0].centroid.x, 640.0, 2.0) << "both stand on the view axis";
  EXPECT_DOUBLE_EQ(m.mean_importance(), 5.0);
  EXPECT_DOUBLE_EQ(weighted_hidden(m), 9.0 * hidden / 10.0);
  EXPECT_DOUBLE_EQ(important_weighted_hidden(m), hidden) << "only the one above the mean";
}

TEST(Occlusion, PairwiseSharesSeparateTheOccluders) {
  ecs::World world;
  test::add_box(world, 0, -120, 60, 10, 30, 8);
  test::add_box(world, -12, -60, 8, 8, 25, 2);
  test::add_box(world, 12, -60, 8, 8, 25, 3);
  test::place_camera(world, {0, 10, 0});
  const OcclusionMeasure m = measure_occlusion(world);
  ASSERT_EQ(m.buildings.size(), 3u);
  EXPECT_GT(m.occlusion(1, 0), 0.0);
  EXPECT_GT(m.occlusion(2, 0), 0.0);
  EXPECT_NEAR(m.occlusion(1, 0), m.occlusion(2, 0), 0.01) << "mirror images";
  EXPECT_NEAR(m.occlusion(1, 0) + m.occlusion(2, 0), m.buildings[0].hidden, 1e-12);
  EXPECT_LT(m.buildings[1].centroid.x, 640.0);
  EXPECT_GT(m.buildings[2].centroid.x, 640.0);
}

TEST(Occlusion, ABuildingOffTheScreenCountsForNothing) {
  ecs::World world;
  test::add_box(world, 0, 60, 10, 10, 20, 10);  // behind the camera
  test::add_box(world, 0, -60, 10, 10, 20, 1);
  test::place_camera(world, {0, 10, 0});
  const OcclusionMeasure m = measure_occlusion(world);
  ASSERT_EQ(m.buildings.size(), 2u);
  EXPECT_EQ(m.buildings[0].covered, 0u);
  EXPECT_EQ(m.buildings[0].hidden, 0.0);
  EXPECT_EQ(weighted_hidden(m), 0.0);
}

TEST(Occlusion, EmptyWithoutACamera) {
  ecs::World world;
  test::add_box(world, 0, -60, 10, 10, 20);
  const OcclusionMeasure m = measure_occlusion(world);
  EXPECT_TRUE(m.buildings.empty());
  EXPECT_EQ(weighted_hidden(m), 0.0);
}

}  // namespace
}  // namespace sks::presentation
