#include "systems/layout/layout_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/layout/layout_parameters.hpp"

namespace sks::layout {
namespace {

TEST(LayoutIntegrator, ASteadyForceSettlesAtItsBalanceWithoutOvershoot) {
  std::vector<LayoutBody> b(1);
  const std::vector<BodyForce> push = {{{0.9, 0.0}, -0.9}};  // balance: 0.1 rad, stretch 0.9
  double largest = 0.0;
  std::uint32_t calm = 0;
  int ticks = 0;
  for (; ticks < 1000 && !settle(calm, step_bodies(b, push)); ++ticks) largest = std::max(largest, b[0].lean.x);
  EXPECT_LT(ticks, 400);
  EXPECT_NEAR(b[0].lean.x, 0.1, 0.002);
  EXPECT_NEAR(b[0].stretch, 0.9, 0.002);
  EXPECT_LE(largest, 0.1 + 1e-9) << "critically damped";
}

TEST(LayoutIntegrator, TheBoundsHoldAndWhatPushesPastThemDoesNotCount) {
  std::vector<LayoutBody> b(1);
  const std::vector<BodyForce> push = {{{0.0, 100.0}, 100.0}};
  StepMotion m;
  for (int t = 0; t < 600; ++t) m = step_bodies(b, push);
  EXPECT_NEAR(b[0].lean.y, max_bend_deg * 3.14159265358979323846 / 180.0, 1e-12);
  EXPECT_EQ(b[0].stretch, max_stretch);
  EXPECT_EQ(m.max_speed, 0.0);
  EXPECT_EQ(m.max_force, 0.0) << "held at the bound, it is at rest";
}

TEST(LayoutIntegrator, ABendTheUserMadePastTheBoundIsKept) {
  std::vector<LayoutBody> b(1);
  b[0].rest_lean = b[0].lean = {0.0, 1.0};  // 57 degrees
  b[0].rest_stretch = b[0].stretch = 2.0;
  const std::vector<BodyForce> none(1);
  step_bodies(b, none);
  EXPECT_EQ(b[0].lean, glm::dvec2(0.0, 1.0));
  EXPECT_EQ(b[0].stretch, 2.0);
}

TEST(LayoutIntegrator, HysteresisHoldsTheCountBetweenTheThresholds) {
  std::uint32_t calm = 0;
  for (int i = 0; i < 10; ++i) settle(calm, {0.0, 0.0});
  EXPECT_EQ(calm, 10u);
  settle(calm, {1.5 * calm_force, 0.0});
  EXPECT_EQ(calm, 10u) << "between the thresholds: held";
  settle(calm, {0.0, 2.5 * calm_speed});
  EXPECT_EQ(calm, 0u) << "past twice: restarted";
  bool settled = false;
  for (std::uint32_t i = 0; i < calm_needed; ++i) settled = settle(calm, {0.0, 0.0});
  EXPECT_TRUE(settled);
}

}  // namespace
}  // namespace sks::layout
