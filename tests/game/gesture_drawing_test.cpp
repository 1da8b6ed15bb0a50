#include "game/gesture_drawing.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "engine/input/script.hpp"
#include "engine/sim/track_player.hpp"
#include "game/draw/drawing_session.hpp"

namespace sks::game {
namespace {

// A drawing session played from script text to its end.
Simulation played(const std::string& script) {
  const input::InputTrack track = input::parse_script(script, "test.txt", tick_rate);
  Simulation simulation = make_drawing_simulation(0);
  TrackPlayer player(simulation, track);
  while (!player.finished()) player.step();
  return simulation;
}

// A horizontal stroke at height y, from tick t.
std::string stroke_at(int t, int y, int length = 120) {
  std::string s;
  for (int i = 0; i <= 4; ++i)
    s += "at " + std::to_string(t + i) + " pen " + (i == 0 ? "down" : "move") + " " + std::to_string(100 + i * length / 4) + " " +
         std::to_string(y) + "\n";
  return s + "at " + std::to_string(t + 5) + " pen up " + std::to_string(100 + length) + " " + std::to_string(y) + "\n";
}

TEST(GestureDrawing, PlanFromAClassList) {
  const GestureDrawingPlan plan = make_gesture_drawing_plan("up,down,circle_clockwise", 3);
  EXPECT_EQ(plan.classes, (std::vector<std::string>{"up", "down", "circle_clockwise"}));
  EXPECT_EQ(plan.total(), 9u);
  EXPECT_THROW(make_gesture_drawing_plan("up,,down", 3), std::runtime_error);
  EXPECT_THROW(make_gesture_drawing_plan("up,down,up", 3), std::runtime_error);
  EXPECT_THROW(make_gesture_drawing_plan("", 3), std::runtime_error);
  EXPECT_THROW(make_gesture_drawing_plan("up", 0), std::runtime_error);
}

TEST(GestureDrawing, PromptAsksForEachClassInTurn) {
  const GestureDrawingPlan plan = make_gesture_drawing_plan("up,down", 2);
  EXPECT_EQ(drawing_prompt(plan, 0), "draw 'up' (1 of 2)");
  EXPECT_EQ(drawing_prompt(plan, 1), "draw 'up' (2 of 2)");
  EXPECT_EQ(drawing_prompt(plan, 2), "draw 'down' (1 of 2)");
  EXPECT_EQ(drawing_prompt(plan, 4).rfind("all 4 gestures drawn", 0), 0u);
}

// An undone stroke is no example: the next one drawn takes its place.
TEST(GestureDrawing, StrokesAreLabelledInDrawingOrderAndUndoTakesOneBack) {
  const Simulation s = played(stroke_at(10, 100) + stroke_at(20, 200) + "at 30 key Z ctrl\n" + stroke_at(40, 300) +
                              stroke_at(50, 400) + stroke_at(60, 500) + stroke_at(70, 600));
  EXPECT_EQ(count_drawn_strokes(s.world()), 5u);
  const std::vector<recognition::StrokePoints> strokes = drawn_strokes(s.world());
  ASSERT_EQ(strokes.size(), 5u);
  const GestureDrawingPlan plan = make_gesture_drawing_plan("a,b", 2);
  const std::vector<recognition::LabelledStroke> labelled = label_drawn_strokes(plan, strokes);
  ASSERT_EQ(labelled.size(), 4u) << "the fifth stroke is beyond the plan";
  const double heights[] = {100, 300, 400, 500};
  const char* names[] = {"a", "a", "b", "b"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(labelled[i].gesture, names[i]) << i;
    EXPECT_DOUBLE_EQ(labelled[i].points.front().y, heights[i]) << i;
    EXPECT_DOUBLE_EQ(labelled[i].points.front().t_ms, 0.0) << "times start at the stroke's first sample";
  }
}

TEST(GestureDrawing, AStrokeStillBeingDrawnIsNotAnExample) {
  const Simulation s = played(stroke_at(10, 100) + "at 20 pen down 100 200\nat 21 pen move 150 200\n");
  EXPECT_EQ(count_drawn_strokes(s.world()), 1u);
}

}  // namespace
}  // namespace sks::game
