#include "systems/layout/automatic_layout_system.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "components/building.hpp"
#include "components/layout_request.hpp"
#include "components/shown_deformation.hpp"
#include "systems/layout/layout_parameters.hpp"
#include "systems/presentation/occlusion.hpp"
#include "tests/systems/layout/layout_test_support.hpp"
#include "tests/systems/presentation/presentation_test_support.hpp"

namespace sks::systems {
namespace {

struct TwoBoxes {
  ecs::World world;
  ecs::Entity important, occluder;
};

// An unimportant box standing in front of an important one, a little to its right.
void set_up(TwoBoxes& site) {
  site.important = presentation::test::add_box(site.world, 0, -120, 24, 10, 30, 9);
  site.occluder = presentation::test::add_box(site.world, 4, -60, 10, 10, 26, 1);
  presentation::test::place_camera(site.world, {0, 12, 0});
  shape_buildings(site.world);
}

TEST(AutomaticLayout, DoesNothingUntilStarted) {
  TwoBoxes site;
  set_up(site);
  const std::vector<ecs::StateHashPart> before = layout::test::component_parts(site.world);
  layout::test::tick(site.world);
  EXPECT_EQ(site.world.read_singleton<AutomaticLayout>(), nullptr);
  EXPECT_EQ(site.world.read<Building>(site.occluder).deformation, BuildingDeformation{});
  EXPECT_EQ(layout::test::component_parts(site.world), before);
}

// Another system asks with a LayoutRequest on its own entity; the layout takes it first in its tick.
TEST(AutomaticLayout, ARequestStartsOrStopsItInTheTickItIsAsked) {
  TwoBoxes site;
  set_up(site);
  const ecs::Entity asker = site.world.create();
  site.world.emplace<LayoutRequest>(asker, LayoutRequest{LayoutAction::start});
  run_automatic_layout(site.world);
  ASSERT_NE(site.world.read_singleton<AutomaticLayout>(), nullptr);
  EXPECT_TRUE(site.world.read_singleton<AutomaticLayout>()->running());
  EXPECT_EQ(site.world.read_singleton<AutomaticLayout>()->tick, 1u) << "started and stepped in the same tick";
  EXPECT_EQ(site.world.find_read<LayoutRequest>(asker), nullptr) << "taken";
  site.world.emplace<LayoutRequest>(asker, LayoutRequest{LayoutAction::stop});
  run_automatic_layout(site.world);
  EXPECT_EQ(site.world.read_singleton<AutomaticLayout>()->phase, LayoutPhase::stopped);
  EXPECT_EQ(site.world.read_singleton<AutomaticLayout>()->tick, 1u) << "a stopped layout takes no step";
}

TEST(AutomaticLayout, TheOccluderBendsAwayAndShrinksUntilItSettles) {
  TwoBoxes site;
  set_up(site);
  start_automatic_layout(site.world);
  const std::uint32_t ticks = layout::test::run_until_done(site.world);
  const AutomaticLayout& layout = *site.world.read_singleton<AutomaticLayout>();
  EXPECT_EQ(layout.phase, LayoutPhase::converged);
  EXPECT_LT(ticks, layout::tick_cap);
  const BuildingDeformation& d = site.world.read<Building>(site.occluder).deformation;
  // It stands right of the important one on the screen: it leans right, toward +x.
  EXPECT_GT(d.bend_angle_deg, 5.0);
  EXPECT_LE(d.bend_angle_deg, layout::max_bend_deg + 1e-9);
  EXPECT_NEAR(d.bend_direction_deg, 0.0, 1e-6);
  EXPECT_LT(d.stretch, 1.0);
  EXPECT_GE(d.stretch, layout::min_stretch);
  const BuildingDeformation& big = site.world.read<Building>(site.important).deformation;
  EXPECT_EQ(big.bend_angle_deg, 0.0);
  EXPECT_GT(big.stretch, 1.0);
  EXPECT_LT(layout.report.important_hidden_after, layout.report.important_hidden_before);
  EXPECT_EQ(layout.report.ticks, ticks);
  std::printf("two boxes: hidden %.4f -> %.4f in %u ticks; bend %.2f deg, stretch %.3f\n", layout.report.important_hidden_before,
              layout.report.important_hidden_after, ticks, d.bend_angle_deg, d.stretch);
}

TEST(AutomaticLayout, OnceSettledTheTargetsStayAndTheShapesComeToRest) {
  TwoBoxes site;
  set_up(site);
  start_automatic_layout(site.world);
  layout::test::run_until_done(site.world);
  ASSERT_EQ(site.world.read_singleton<AutomaticLayout>()->phase, LayoutPhase::converged);
  const BuildingDeformation settled = site.world.read<Building>(site.occluder).deformation;
  for (int t = 0; t < 300; ++t) {
    layout::test::tick(site.world);
    ASSERT_EQ(site.world.read<Building>(site.occluder).deformation, settled) << "tick " << t;
  }
  EXPECT_EQ(site.world.read<ShownDeformation>(site.occluder).deformation, settled) << "the animation landed";
  const std::vector<ecs::StateHashPart> rest = layout::test::component_parts(site.world);
  layout::test::tick(site.world);
  EXPECT_EQ(layout::test::component_parts(site.world), rest) << "nothing moves any more";
}

TEST(AutomaticLayout, TheSameRunGivesTheSameStateTickByTick) {
  TwoBoxes a, b;
  set_up(a);
  set_up(b);
  start_automatic_layout(a.world);
  start_automatic_layout(b.world);
  for (int t = 0; t < 400; ++t) {
    layout::test::tick(a.world);
    layout::test::tick(b.world);
    ASSERT_EQ(a.world.state_hash(ecs::HashMode::full).combined, b.world.state_hash(ecs::HashMode::full).combined) << "tick " << t;
    ASSERT_EQ(a.world.state_hash().combined, a.world.state_hash(ecs::HashMode::full).combined) << "tick " << t;
  }
}

TEST(AutomaticLayout, StoppingLeavesTheTargetsAndReports) {
  TwoBoxes site;
  set_up(site);
  start_automatic_layout(site.world);
  for (int t = 0; t < 20; ++t) layout::test::tick(site.world);
  const BuildingDeformation partway = site.world.read<Building>(site.occluder).deformation;
  EXPECT_GT(partway.bend_angle_deg, 0.0);
  stop_automatic_layout(site.world);
  const AutomaticLayout& layout = *site.world.read_singleton<AutomaticLayout>();
  EXPECT_EQ(layout.phase, LayoutPhase::stopped);
  EXPECT_EQ(layout.report.ticks, 20u);
  layout::test::tick(site.world);
  EXPECT_EQ(site.world.read<Building>(site.occluder).deformation, partway);
}

TEST(AutomaticLayout, StartsFromTheTargetsItFinds) {
  TwoBoxes site;
  set_up(site);
  site.world.get<Building>(site.occluder).deformation.bend_angle_deg = 10.0;
  site.world.get<Building>(site.occluder).deformation.bend_direction_deg = 180.0;
  start_automatic_layout(site.world);
  const AutomaticLayout& layout = *site.world.read_singleton<AutomaticLayout>();
  ASSERT_EQ(layout.bodies.size(), 2u);
  EXPECT_NEAR(layout.bodies[1].rest_lean.x, -10.0 * 3.14159265358979323846 / 180.0, 1e-12);
  EXPECT_NEAR(layout.bodies[1].rest_lean.y, 0.0, 1e-12);
}

}  // namespace
}  // namespace sks::systems
