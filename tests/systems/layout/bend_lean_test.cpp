#include "systems/layout/bend_lean.hpp"

#include <gtest/gtest.h>

namespace sks::layout {
namespace {

constexpr double degree = 3.14159265358979323846 / 180.0;

TEST(BendLean, NinetyDegreesLeansTowardMinusZ) {
  BuildingDeformation d;
  d.bend_angle_deg = 20.0;
  d.bend_direction_deg = 90.0;
  const glm::dvec2 lean = lean_of(d);
  EXPECT_NEAR(lean.x, 0.0, 1e-15);
  EXPECT_NEAR(lean.y, -20.0 * degree, 1e-15);
}

TEST(BendLean, GoesThereAndBackKeepingTwistAndBumps) {
  BuildingDeformation d;
  d.bend_angle_deg = 30.0;
  d.bend_direction_deg = 225.0;
  d.twist_deg = 15.0;
  d.bumps.push_back({0.5, 0.2, 0.3});
  const BuildingDeformation back = with_lean(d, lean_of(d), 0.8);
  EXPECT_NEAR(back.bend_angle_deg, 30.0, 1e-12);
  EXPECT_NEAR(back.bend_direction_deg, 225.0, 1e-12);
  EXPECT_EQ(back.stretch, 0.8);
  EXPECT_EQ(back.twist_deg, 15.0);
  EXPECT_EQ(back.bumps, d.bumps);
}

TEST(BendLean, NoLeanKeepsTheDirection) {
  BuildingDeformation d;
  d.bend_direction_deg = 123.0;
  const BuildingDeformation back = with_lean(d, {0.0, 0.0}, 1.0);
  EXPECT_EQ(back.bend_angle_deg, 0.0);
  EXPECT_EQ(back.bend_direction_deg, 123.0);
}

}  // namespace
}  // namespace sks::layout
