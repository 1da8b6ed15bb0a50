#include "systems/recognition/gesture_recognition_system.hpp"

#include <gtest/gtest.h>

#include "components/gesture.hpp"
#include "engine/ecs/snapshot.hpp"
#include "systems/recognition/gesture_classifier.hpp"
#include "tests/systems/recognition/synthetic_strokes.hpp"
#include "tests/systems/system_test_support.hpp"

namespace sks::systems {
namespace {

using recognition::test::polyline;

// A set of strokes across the canvas: right, down and a v, three examples each, sampled once a
// tick (60 Hz) at three speeds, as the stroke capture records them.
std::string gesture_set_json() {
  std::vector<recognition::LabelledStroke> strokes;
  for (std::uint64_t e = 1; e <= 3; ++e) {
    const int samples = 8 + 2 * static_cast<int>(e);
    const double tick_ms = 1000.0 / 60.0;
    strokes.push_back({"right", "", "", polyline({{100, 300}, {400, 300}}, samples, 4.0, e, tick_ms)});
    strokes.push_back({"down", "", "", polyline({{300, 100}, {300, 400}}, samples, 4.0, e, tick_ms)});
    strokes.push_back({"v", "", "", polyline({{100, 100}, {250, 350}, {400, 100}}, samples, 4.0, e, tick_ms)});
  }
  return recognition::gesture_set_to_json(recognition::train_gesture_set(strokes));
}

Simulation gesture_systems(const std::string& set_json) {
  Simulation sim({{"pointer", update_pointer}, {"history", apply_history_keys}, {"strokes", capture_strokes},
                  {"gestures", recognize_gestures}},
                 0);
  sim.world().singleton<recognition::GestureClassifier>().set_json = set_json;
  return sim;
}

// A pen stroke from (x0, y0) to (x1, y1) over ticks `start` to `start + 10`, then a lift.
std::string drag(int start, double x0, double y0, double x1, double y1) {
  std::string s;
  for (int i = 0; i <= 10; ++i) {
    const double u = i / 10.0;
    s += "at " + std::to_string(start + i) + " pen " + (i == 0 ? "down " : "move ") + std::to_string(x0 + u * (x1 - x0)) + " " +
         std::to_string(y0 + u * (y1 - y0)) + "\n";
  }
  return s + "at " + std::to_string(start + 11) + " pen up " + std::to_string(x1) + " " + std::to_string(y1) + "\n";
}

std::vector<const Gesture*> gestures(ecs::World& w) {
  std::vector<const Gesture*> out;
  w.view<const Stroke, const Gesture>().each([&](const Stroke&, const Gesture& g) { out.push_back(&g); });
  return out;
}

TEST(GestureRecognitionSystem, AFinishedStrokeGetsItsGestureOnce) {
  Simulation sim = gesture_systems(gesture_set_json());
  test::run_script(sim, drag(1, 120, 500, 420, 505) + drag(20, 600, 80, 603, 390));
  const auto found = gestures(sim.world());
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0]->name, "right");
  EXPECT_TRUE(found[0]->accepted);
  EXPECT_EQ(found[1]->name, "down");
  recognize_gestures(sim.world());
  EXPECT_EQ(gestures(sim.world()).size(), 2u);
}

TEST(GestureRecognitionSystem, AStrokeStillDrawnHasNoGesture) {
  Simulation sim = gesture_systems(gesture_set_json());
  test::run_script(sim, "at 1 pen down 100 100\nat 2 pen move 200 100\nat 3 pen move 300 100\n");
  EXPECT_TRUE(gestures(sim.world()).empty());
}

TEST(GestureRecognitionSystem, WithoutAClassifierTheStateIsThatOfDrawingAlone) {
  Simulation with_system({{"pointer", update_pointer}, {"history", apply_history_keys}, {"strokes", capture_strokes},
                          {"gestures", recognize_gestures}},
                         0);
  Simulation without = test::drawing_systems();
  const std::string script = drag(1, 120, 500, 420, 505);
  test::run_script(with_system, script);
  test::run_script(without, script);
  EXPECT_TRUE(gestures(with_system.world()).empty());
  EXPECT_EQ(with_system.world().state_hash(ecs::HashMode::full).combined, without.world().state_hash(ecs::HashMode::full).combined);
}

TEST(GestureRecognitionSystem, AnEmptySetRecognizesNothing) {
  Simulation sim = gesture_systems("");
  test::run_script(sim, drag(1, 120, 500, 420, 505));
  EXPECT_TRUE(gestures(sim.world()).empty());
}

TEST(GestureRecognitionSystem, SameInputSameStateHashesAndASnapshotReplaysTheSame) {
  const std::string set = gesture_set_json();
  const std::string script = drag(1, 120, 500, 420, 505) + drag(20, 100, 100, 250, 350);
  Simulation a = gesture_systems(set);
  Simulation b = gesture_systems(set);
  test::run_script(a, script);
  test::run_script(b, script);
  EXPECT_EQ(a.world().state_hash(ecs::HashMode::full).combined, b.world().state_hash(ecs::HashMode::full).combined);
  ASSERT_EQ(gestures(a.world()).size(), 2u);
  EXPECT_EQ(gestures(a.world())[0]->score, gestures(b.world())[0]->score);

  // A snapshot carries the classifier's text; its parsed cache is rebuilt when missing.
  Simulation c = gesture_systems(set);
  c.world().restore(a.world().snapshot());
  c.world().singleton<recognition::GestureClassifier>().parsed.reset();
  test::run_script(a, drag(40, 300, 100, 300, 400));
  test::run_script(c, drag(40, 300, 100, 300, 400));
  EXPECT_EQ(a.world().state_hash(ecs::HashMode::full).combined, c.world().state_hash(ecs::HashMode::full).combined);
}

TEST(GestureRecognitionSystem, AStrokeBeingDrawnCarriesAHintThatGoesWhenItIsFinished) {
  Simulation sim = gesture_systems(gesture_set_json());
  // A v over ticks 1 to 21; at tick 16 three quarters of it are drawn.
  std::string first, rest;
  for (int i = 0; i <= 20; ++i) {
    const double x = 100.0 + 15.0 * i;
    const double y = i <= 10 ? 100.0 + 25.0 * i : 350.0 - 25.0 * (i - 10);
    (i <= 15 ? first : rest) += "at " + std::to_string(i + 1) + " pen " + (i == 0 ? "down " : "move ") + std::to_string(x) + " " +
                                 std::to_string(y) + "\n";
  }
  test::run_script(sim, first);
  std::vector<const DrawingHint*> hints;
  sim.world().view<const DrawingHint>().each([&](const DrawingHint& h) { hints.push_back(&h); });
  ASSERT_EQ(hints.size(), 1u);
  EXPECT_EQ(hints[0]->name, "v");
  EXPECT_TRUE(hints[0]->available);
  EXPECT_GE(hints[0]->drawn, 0.5);
  test::run_script(sim, rest + "at 22 pen up 400 100\n");
  std::size_t left = 0;
  sim.world().view<const DrawingHint>().each([&](const DrawingHint&) { ++left; });
  EXPECT_EQ(left, 0u);
  ASSERT_EQ(gestures(sim.world()).size(), 1u);
  EXPECT_EQ(gestures(sim.world())[0]->name, "v");
  EXPECT_TRUE(gestures(sim.world())[0]->accepted);
}

}  // namespace
}  // namespace sks::systems
