#include "systems/history/history_system.hpp"

#include <gtest/gtest.h>

#include "tests/systems/system_test_support.hpp"

namespace sks::systems {
namespace {

constexpr const char* two_strokes =
    "at 1 pen down 10 10\nat 2 pen up 100 10\n"
    "at 3 pen down 10 50\nat 4 pen up 100 50\n";

TEST(History, CtrlZUndoesTheLastStrokeAndCtrlShiftZRedoesIt) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, two_strokes);
  test::run_script(sim, "at 5 key Z ctrl\n");
  auto visible = test::visible_strokes(sim.world());
  ASSERT_EQ(visible.size(), 1u);
  EXPECT_FLOAT_EQ(visible[0]->points[0].position.y, 10.0f);
  test::run_script(sim, "at 6 key Z ctrl\nat 7 key Z ctrl\n");
  EXPECT_TRUE(test::visible_strokes(sim.world()).empty()) << "extra undos do nothing";
  test::run_script(sim, "at 8 key Z ctrl shift\n");
  visible = test::visible_strokes(sim.world());
  ASSERT_EQ(visible.size(), 1u);
  EXPECT_FLOAT_EQ(visible[0]->points[0].position.y, 10.0f);
  test::run_script(sim, "at 9 key Y ctrl\nat 10 key Y ctrl\n");
  EXPECT_EQ(test::visible_strokes(sim.world()).size(), 2u);
}

TEST(History, ZWithoutCtrlDoesNothing) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, two_strokes);
  test::run_script(sim, "at 5 key Z\nat 6 key Z shift\n");
  EXPECT_EQ(test::visible_strokes(sim.world()).size(), 2u);
}

TEST(History, UndoOfAnEraseBringsTheStrokesBack) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, two_strokes);
  test::run_script(sim, "at 6 pen down 50 0 eraser\nat 7 pen move 50 60\nat 8 pen up 50 60\n");
  EXPECT_TRUE(test::visible_strokes(sim.world()).empty());
  test::run_script(sim, "at 9 key Z ctrl\n");
  EXPECT_EQ(test::visible_strokes(sim.world()).size(), 2u);
}

TEST(History, DrawingAfterUndoDiscardsTheRedoBranch) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, two_strokes);
  test::run_script(sim, "at 5 key Z ctrl\nat 6 pen down 10 90\nat 7 pen up 100 90\nat 8 key Z ctrl shift\n");
  std::size_t total = 0;
  sim.world().view<const Stroke>().each([&](const Stroke&) { ++total; });
  EXPECT_EQ(total, 2u) << "the undone stroke is destroyed, not kept hidden";
  EXPECT_EQ(test::visible_strokes(sim.world()).size(), 2u);
  EXPECT_EQ(sim.world().read_singleton<EditHistory>()->actions.size(), 2u);
}

}  // namespace
}  // namespace sks::systems
