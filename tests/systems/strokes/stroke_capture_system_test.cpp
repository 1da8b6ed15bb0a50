#include "systems/strokes/stroke_capture_system.hpp"

#include <gtest/gtest.h>

#include "tests/systems/system_test_support.hpp"

namespace sks::systems {
namespace {

TEST(StrokeCapture, APenDragBecomesOneStrokeWithItsSamples) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim,
                   "at 1 pen down 100 100 pressure 0.2\n"
                   "at 1 pen move 110 100 pressure 0.6\n"
                   "at 2 pen move 120 105 pressure 0.9 time 40\n"
                   "at 3 pen up 130 105\n");
  const auto strokes = test::visible_strokes(sim.world());
  ASSERT_EQ(strokes.size(), 1u);
  const Stroke& s = *strokes[0];
  EXPECT_TRUE(s.finished);
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_FLOAT_EQ(s.points[0].position.x, 100.0f);
  EXPECT_NEAR(s.points[1].pressure, 0.6f, 1e-4f);
  EXPECT_EQ(s.points[2].time_us, 40000u);
  EXPECT_FLOAT_EQ(s.points[3].pressure, 0.0f) << "the lift tapers the end";
  const EditHistory* h = sim.world().read_singleton<EditHistory>();
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->applied, 1u);
}

TEST(StrokeCapture, SamplesCloserThanHalfAPixelOnlyUpdatePressure) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim,
                   "at 1 pen down 10 10 pressure 0.2\n"
                   "at 2 pen move 10.2 10 pressure 0.7\n"
                   "at 3 pen move 20 10 pressure 0.7\n"
                   "at 4 pen up 20 10\n");
  const Stroke& s = *test::visible_strokes(sim.world())[0];
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_NEAR(s.points[0].pressure, 0.7f, 1e-4f);
}

TEST(StrokeCapture, StrokesAreNumberedInDrawingOrder) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim,
                   "at 1 pen down 10 10\nat 2 pen up 20 10\n"
                   "at 3 mouse down 10 50 left\nat 4 mouse move 30 50\nat 5 mouse up 30 50 left\n"
                   "at 6 pen down 10 90\nat 7 pen up 20 90\n");
  std::vector<std::uint32_t> sequences;
  sim.world().view<const Stroke>().each([&](const Stroke& s) { sequences.push_back(s.sequence); });
  EXPECT_EQ(sequences, (std::vector<std::uint32_t>{1, 2, 3}));
}

TEST(StrokeCapture, ARightDragDrawsNothing) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, "at 1 mouse down 10 10 right\nat 2 mouse move 50 50\nat 3 mouse up 50 50 right\n");
  EXPECT_TRUE(test::visible_strokes(sim.world()).empty());
}

TEST(StrokeCapture, TheEraserHidesTheStrokesItTouchesAsOneEdit) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim,
                   "at 1 pen down 100 100\nat 2 pen up 300 100\n"
                   "at 3 pen down 100 200\nat 4 pen up 300 200\n"
                   "at 5 pen down 100 400\nat 6 pen up 300 400\n"
                   // one fast eraser sample from above the first line to below the second
                   "at 8 pen down 200 50 eraser\nat 9 pen move 200 250\nat 10 pen up 200 250\n");
  const auto visible = test::visible_strokes(sim.world());
  ASSERT_EQ(visible.size(), 1u) << "the sweep between samples erased both lines it crossed";
  EXPECT_FLOAT_EQ(visible[0]->points[0].position.y, 400.0f);
  std::size_t eraser_paths = 0;
  sim.world().view<const Stroke>().each([&](const Stroke& s) { eraser_paths += s.kind == StrokeKind::eraser; });
  EXPECT_EQ(eraser_paths, 0u) << "the eraser's own path is not kept";
  const EditHistory* h = sim.world().read_singleton<EditHistory>();
  ASSERT_EQ(h->actions.size(), 4u);
  EXPECT_EQ(h->actions.back().kind, EditKind::erase_strokes);
  EXPECT_EQ(h->actions.back().strokes.size(), 2u);
}

TEST(StrokeCapture, AMissingReleaseClosesTheStrokeAtTheNextPress) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, "at 1 pen down 10 10\nat 2 pen move 40 10\nat 3 pen down 10 80\nat 4 pen up 40 80\n");
  const auto strokes = test::visible_strokes(sim.world());
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_TRUE(strokes[0]->finished);
  EXPECT_TRUE(strokes[1]->finished);
}

}  // namespace
}  // namespace sks::systems
