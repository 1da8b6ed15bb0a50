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

TEST(BuildingOperators, ABumpWhereThereIsOneAddsToIt) {
  const BuildingDeformation once = bump({}, 0.5, 0.25, true);
  const BuildingDeformation twice = bump(once, 0.5 + 0.4 * bump_extent, 0.25, true);
  ASSERT_EQ(twice.bumps.size(), 1u) << "within half an extent: the same bump, stronger";
  EXPECT_DOUBLE_EQ(twice.bumps[0].amount, 2.0 * once.bumps[0].amount);
  EXPECT_TRUE(bump(once, 0.5, 0.25, false).bumps.empty()) << "a deflation as strong as the inflation leaves nothing";
  EXPECT_DOUBLE_EQ(bump(bump(once, 0.5, 9.0, true), 0.5, 9.0, true).bumps[0].amount, max_inflation) << "still within bounds";
}

TEST(BuildingOperators, ABuildingNeverHoldsMoreBumpsThanAFileMay) {
  BuildingDeformation d;
  for (int stroke = 0; stroke < 500; ++stroke) {
    const double level = static_cast<double>((stroke * 37) % 101) / 100.0;
    d = bump(d, level, 0.1 * (stroke % 7), stroke % 3 != 0);
    ASSERT_LE(d.bumps.size(), max_deformation_bumps) << "after stroke " << stroke;
    for (const DeformationBump& b : d.bumps) {
      ASSERT_GE(b.amount, max_deflation);
      ASSERT_LE(b.amount, max_inflation);
    }
  }
  EXPECT_GE(d.bumps.size(), 8u) << "strokes all over the height keep bumps all over it";
}

}  // namespace
}  // namespace sks::dispatch
