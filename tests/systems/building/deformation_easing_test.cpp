#include "systems/building/deformation_easing.hpp"

#include <gtest/gtest.h>

namespace sks::building {
namespace {

// Ticks until the shown deformation is the target, at most `limit`.
int ticks_to_land(BuildingDeformation& shown, const BuildingDeformation& target, int limit = 1000) {
  for (int tick = 1; tick <= limit; ++tick) {
    shown = ease_toward(shown, target);
    if (shown == target) return tick;
  }
  return -1;
}

TEST(DeformationEasing, ATargetIsApproachedSmoothlyAndLandedOnExactly) {
  BuildingDeformation shown, target;
  target.stretch = 1.6;
  target.twist_deg = 90.0;
  const BuildingDeformation first = ease_toward(shown, target);
  EXPECT_NEAR(first.stretch, 1.0 + 0.6 * easing_share, 1e-12);
  EXPECT_NEAR(first.twist_deg, 90.0 * easing_share, 1e-12);
  const int ticks = ticks_to_land(shown, target);
  EXPECT_GT(ticks, 30) << "a visible animation, not a jump";
  EXPECT_LT(ticks, 120) << "settled within two seconds";
}

TEST(DeformationEasing, AtTheTargetNothingChanges) {
  BuildingDeformation target;
  target.bend_angle_deg = 20.0;
  target.bumps = {{0.5, 0.2, 0.3}};
  EXPECT_EQ(ease_toward(target, target), target);
}

TEST(DeformationEasing, BumpsGrowFromNothingAndShrinkAway) {
  BuildingDeformation shown, target;
  target.bumps = {{0.7, 0.1, 0.4}};
  const BuildingDeformation first = ease_toward(shown, target);
  ASSERT_EQ(first.bumps.size(), 1u);
  EXPECT_DOUBLE_EQ(first.bumps[0].height, 0.7);
  EXPECT_NEAR(first.bumps[0].amount, 0.4 * easing_share, 1e-12);
  ASSERT_GT(ticks_to_land(shown, target), 0);
  EXPECT_GT(ticks_to_land(shown, BuildingDeformation{}), 0) << "the bump shrinks and is dropped";
  EXPECT_TRUE(shown.bumps.empty());
}

TEST(DeformationEasing, AnUnbentBuildingTakesItsNewBendDirectionAtOnce) {
  BuildingDeformation shown, target;
  target.bend_angle_deg = 30.0;
  target.bend_direction_deg = 200.0;
  EXPECT_DOUBLE_EQ(ease_toward(shown, target).bend_direction_deg, 200.0);
}

TEST(DeformationEasing, ABendDirectionTurnsTheShorterWayRound) {
  BuildingDeformation shown, target;
  shown.bend_angle_deg = target.bend_angle_deg = 20.0;
  shown.bend_direction_deg = 350.0;
  target.bend_direction_deg = 10.0;
  EXPECT_NEAR(ease_toward(shown, target).bend_direction_deg, 350.0 + 20.0 * easing_share, 1e-12);
  EXPECT_GT(ticks_to_land(shown, target), 0);
  EXPECT_DOUBLE_EQ(shown.bend_direction_deg, 10.0);
}

}  // namespace
}  // namespace sks::building
