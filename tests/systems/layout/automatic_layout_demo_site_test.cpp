// The automatic layout on the shipped demo site from its first viewpoint, run by the presentation
// session itself (issue 7: it must lower the hidden share of the important buildings and stop in a
// bounded number of ticks).

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "components/automatic_layout.hpp"
#include "components/building.hpp"
#include "components/presentation_camera.hpp"
#include "components/viewpoint.hpp"
#include "game/presentation/presentation_session.hpp"
#include "systems/layout/automatic_layout_system.hpp"
#include "systems/layout/layout_parameters.hpp"
#include "systems/presentation/occlusion.hpp"
#include "tests/systems/layout/layout_test_support.hpp"

namespace sks::systems {
namespace {

const std::filesystem::path site = std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf";

Simulation demo() { return game::make_presentation_simulation(0, game::load_presentation_scene(site), ""); }

std::uint32_t run_until_done(Simulation& s) {
  std::uint32_t ticks = 0;
  while (ticks < 2 * layout::tick_cap && s.world().read_singleton<AutomaticLayout>()->running()) {
    s.step({});
    ++ticks;
  }
  return ticks;
}

TEST(AutomaticLayoutDemoSite, LowersTheImportantBuildingsHiddenShareAndStops) {
  Simulation s = demo();
  ASSERT_EQ(s.world().read_singleton<PresentationCamera>()->viewpoint, 0u);
  const presentation::OcclusionMeasure before = presentation::measure_occlusion(s.world());
  start_automatic_layout(s.world());
  const std::uint32_t ticks = run_until_done(s);
  const AutomaticLayout layout = *s.world().read_singleton<AutomaticLayout>();
  EXPECT_EQ(layout.phase, LayoutPhase::converged);
  EXPECT_LT(ticks, layout::tick_cap);
  // Let the last of the easing land before measuring what the audience sees.
  for (int t = 0; t < 120; ++t) s.step({});
  const presentation::OcclusionMeasure after = presentation::measure_occlusion(s.world());
  EXPECT_LT(presentation::important_weighted_hidden(after), presentation::important_weighted_hidden(before));
  EXPECT_LT(presentation::weighted_hidden(after), presentation::weighted_hidden(before));
  EXPECT_LT(layout.report.important_hidden_after, layout.report.important_hidden_before);
  std::printf("demo site, viewpoint 0: important hidden %.4f -> %.4f, all buildings %.4f -> %.4f, settled in %u ticks\n",
              presentation::important_weighted_hidden(before), presentation::important_weighted_hidden(after),
              presentation::weighted_hidden(before), presentation::weighted_hidden(after), ticks);
  for (std::size_t k = 0; k < after.buildings.size(); ++k) {
    const Building& b = s.world().read<Building>(after.buildings[k].entity);
    std::printf("  %-16s I=%2u hidden %.3f -> %.3f  bend %5.1f deg toward %5.1f, stretch %.3f\n", b.name.c_str(), b.importance,
                before.buildings[k].hidden, after.buildings[k].hidden, b.deformation.bend_angle_deg, b.deformation.bend_direction_deg,
                b.deformation.stretch);
  }
}

TEST(AutomaticLayoutDemoSite, TheSameRunGivesTheSameHashesAndThenStaysStill) {
  Simulation a = demo(), b = demo();
  start_automatic_layout(a.world());
  start_automatic_layout(b.world());
  std::uint32_t t = 0;
  for (; t < layout::tick_cap && a.world().read_singleton<AutomaticLayout>()->running(); ++t) {
    a.step({});
    b.step({});
    ASSERT_EQ(a.world().state_hash().combined, b.world().state_hash().combined) << "tick " << t;
  }
  ASSERT_EQ(a.world().read_singleton<AutomaticLayout>()->phase, LayoutPhase::converged);
  std::vector<BuildingDeformation> settled;
  a.world().view<const Building>().each([&](const Building& building) { settled.push_back(building.deformation); });
  for (int k = 0; k < 200; ++k) {
    a.step({});
    std::size_t i = 0;
    a.world().view<const Building>().each([&](const Building& building) { ASSERT_EQ(building.deformation, settled[i++]); });
  }
  const std::vector<ecs::StateHashPart> rest = layout::test::component_parts(a.world());
  a.step({});
  EXPECT_EQ(layout::test::component_parts(a.world()), rest) << "no trembling: the site is still";
}

TEST(AutomaticLayoutDemoSite, SettlesFromEveryViewpoint) {
  std::vector<Viewpoint> viewpoints;
  demo().world().view<const Viewpoint>().each([&](const Viewpoint& v) { viewpoints.push_back(v); });
  ASSERT_FALSE(viewpoints.empty());
  for (const Viewpoint& v : viewpoints) {
    Simulation s = demo();
    PresentationCamera& camera = s.world().singleton<PresentationCamera>();
    camera.position = v.position;
    camera.orientation = v.orientation;
    camera.yfov = v.yfov;
    start_automatic_layout(s.world());
    const std::uint32_t ticks = run_until_done(s);
    const AutomaticLayout& layout = *s.world().read_singleton<AutomaticLayout>();
    EXPECT_EQ(layout.phase, LayoutPhase::converged) << v.name;
    EXPECT_LE(layout.report.important_hidden_after, layout.report.important_hidden_before) << v.name;
    std::printf("viewpoint %s: important hidden %.4f -> %.4f, all %.4f -> %.4f, %u ticks\n", v.name.c_str(),
                layout.report.important_hidden_before, layout.report.important_hidden_after, layout.report.hidden_before,
                layout.report.hidden_after, ticks);
  }
}

}  // namespace
}  // namespace sks::systems
