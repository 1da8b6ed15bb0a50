#include "systems/dispatch/building_operators.hpp"

#include <gtest/gtest.h>

namespace sks::dispatch {
namespace {

TEST(BuildingOperators, StrokeLengthSetsTheStretch) {
  EXPECT_DOUBLE_EQ(stretch({}, 100, 100, true).stretch, 2.0);
  EXPECT_DOUBLE_EQ(stretch({}, 50, 100, false).stretch, 0.75);
  EXPECT_DOUBLE_EQ(stretch({}, 500, 100, false).stretch, 0.1) << "never below a tenth";
}

TEST(BuildingOperators, BendsAddAsLeansOnTheGround) {
  const glm::dvec3 right{1, 0, 0};  // the camera looks along -z
  const BuildingDeformation r = bend({}, 100, 100, right, true);
  EXPECT_NEAR(r.bend_angle_deg, bend_per_height_deg, 1e-9);
  EXPECT_NEAR(r.bend_direction_deg, 0.0, 1e-9) << "toward +x";
  const BuildingDeformation back = bend(r, 100, 100, right, false);
  EXPECT_NEAR(back.bend_angle_deg, 0.0, 1e-9) << "a bend to the left straightens a bend to the right";
  const BuildingDeformation other = bend({}, 100, 100, {0, 0, -1}, true);
  EXPECT_NEAR(other.bend_direction_deg, 90.0, 1e-9) << "90 degrees is -z";
  EXPECT_NEAR(bend({}, 1000, 100, right, true).bend_angle_deg, max_bend_deg, 1e-9);
}

TEST(BuildingOperators, CirclesTwistBothWays) {
  EXPECT_NEAR(twist({}, 50, 50, true).twist_deg, -twist_per_width_deg, 1e-9);
  EXPECT_NEAR(twist({}, 25, 50, false).twist_deg, 0.5 * twist_per_width_deg, 1e-9);
  EXPECT_NEAR(twist({}, 500, 50, false).twist_deg, max_twist_deg, 1e-9);
}

TEST(BuildingOperators, BumpsInflateOrDeflateWhereTheStrokeCrossed) {
  const BuildingDeformation in = bump({}, 0.7, 0.5, true);
  ASSERT_EQ(in.bumps.size(), 1u);
  EXPECT_DOUBLE_EQ(in.bumps[0].height, 0.7);
  EXPECT_GT(in.bumps[0].amount, 0.0);
  const BuildingDeformation out = bump(in, 1.4, 5.0, false);
  ASSERT_EQ(out.bumps.size(), 2u);
  EXPECT_DOUBLE_EQ(out.bumps[1].height, 1.0);
  EXPECT_DOUBLE_EQ(out.bumps[1].amount, max_deflation);
}

}  // namespace
}  // namespace sks::dispatch
