// The shipped presentation gesture set (assets/gestures/presentation.json, trained from the
// generated examples beside it): ideal strokes of every class are recognised, the
// orientation-sensitive pairs are told apart, and a scribble is rejected; a stroke gets the same
// gesture whatever rate or bursts its samples came in, and however slowly a hand drew it.

#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "systems/recognition/gesture_set.hpp"

namespace sks::recognition {
namespace {

StrokePoints path(int samples, const auto& at) {
  StrokePoints points;
  for (int i = 0; i <= samples; ++i) {
    const double t = static_cast<double>(i) / samples;
    const auto [x, y] = at(t);
    points.push_back({x, y, 8.0 * i});
  }
  return points;
}

class PresentationGestureSet : public ::testing::Test {
 protected:
  std::string classify(const StrokePoints& stroke) const {
    const Recognition r = recognize(set_.recognizer, stroke, RecognizerKind::combined);
    return r.accepted ? set_.class_names[r.best] : "rejected";
  }
  GestureSet set_ = open_gesture_set(std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/gestures/presentation.json");
};

TEST_F(PresentationGestureSet, HasTheThesisGesturesAndTheViewpointChevrons) {
  EXPECT_EQ(set_.class_names,
            (std::vector<std::string>{"circle_anticlockwise", "circle_clockwise", "down", "left", "next_viewpoint",
                                      "previous_viewpoint", "right", "up"}));
}

TEST_F(PresentationGestureSet, IdealStrokesOfEveryClassAreRecognised) {
  constexpr double pi = 3.14159265358979323846;
  EXPECT_EQ(classify(path(30, [](double t) { return std::pair{500.0, 400.0 - 150 * t}; })), "up");
  EXPECT_EQ(classify(path(30, [](double t) { return std::pair{500.0, 300.0 + 150 * t}; })), "down");
  EXPECT_EQ(classify(path(30, [](double t) { return std::pair{600.0 - 150 * t, 300.0}; })), "left");
  EXPECT_EQ(classify(path(30, [](double t) { return std::pair{400.0 + 150 * t, 300.0}; })), "right");
  // y grows downward: clockwise on screen is +angle from the top.
  EXPECT_EQ(classify(path(40, [&](double t) { return std::pair{500 + 80 * std::sin(2.1 * pi * t), 300 - 80 * std::cos(2.1 * pi * t)}; })),
            "circle_clockwise");
  EXPECT_EQ(classify(path(40, [&](double t) { return std::pair{500 - 80 * std::sin(2.1 * pi * t), 300 - 80 * std::cos(2.1 * pi * t)}; })),
            "circle_anticlockwise");
  // As the examples are made: as wide as 0.6 of its height, the tip half-way down.
  const auto chevron = [](double side) {
    return [side](double t) {
      return t < 0.5 ? std::pair{500 + side * 240 * t, 300 + 200 * t} : std::pair{500 + side * 240 * (1 - t), 300 + 200 * t};
    };
  };
  EXPECT_EQ(classify(path(40, chevron(1.0))), "next_viewpoint");
  EXPECT_EQ(classify(path(40, chevron(-1.0))), "previous_viewpoint");
}

TEST_F(PresentationGestureSet, AScribbleIsNoGesture) {
  EXPECT_EQ(classify(path(40, [](double t) {
              const int i = static_cast<int>(t * 40);
              return std::pair{500.0 + (i % 2 == 0 ? -30 : 30) + i, 300.0 + 7 * ((i * 7) % 5)};
            })),
            "rejected");
}

using Path = std::function<std::pair<double, double>(double)>;

// Where a hand is at `seconds` into a stroke of `duration`: along the path with the minimum-jerk
// speed profile of a reaching movement (slow at both ends).
std::pair<double, double> hand_at(const Path& at, double seconds, double duration) {
  const double u = std::min(seconds / duration, 1.0);
  return at(u * u * u * (10.0 - 15.0 * u + 6.0 * u * u));
}

// Sampled at `hz` with the times the samples were made.
StrokePoints sampled(const Path& at, double duration, double hz) {
  StrokePoints points;
  for (int i = 0; static_cast<double>(i) / hz <= duration; ++i) {
    const auto [x, y] = hand_at(at, i / hz, duration);
    points.push_back({x, y, 1000.0 * i / hz});
  }
  return points;
}

// The 60 Hz samples as a loop stuck in slow frames hands them over: 8 at a time every 8 ticks,
// each stamped when it was polled, 0.1 ms after the one before.
StrokePoints in_bursts(const Path& at, double duration) {
  StrokePoints points = sampled(at, duration, 60.0);
  for (std::size_t i = 0; i < points.size(); ++i)
    points[i].t_ms = 1000.0 * static_cast<double>(i / 8 * 8 + 8) / 60.0 + 0.1 * static_cast<double>(i % 8);
  return points;
}

TEST_F(PresentationGestureSet, AStrokeGetsTheSameGestureAtAnyRateInBurstsAndAtAHandsOwnPace) {
  constexpr double pi = 3.14159265358979323846;
  const std::vector<std::pair<std::string, Path>> strokes = {
      {"up", [](double t) { return std::pair{500.0, 420.0 - 180 * t}; }},
      {"down", [](double t) { return std::pair{500.0, 260.0 + 180 * t}; }},
      {"left", [](double t) { return std::pair{640.0 - 200 * t, 300.0 + 10 * t}; }},
      {"right", [](double t) { return std::pair{420.0 + 200 * t, 300.0 - 10 * t}; }},
      {"circle_clockwise", [&](double t) { return std::pair{500 + 90 * std::sin(2.1 * pi * t), 300 - 90 * std::cos(2.1 * pi * t)}; }},
      {"circle_anticlockwise", [&](double t) { return std::pair{500 - 90 * std::sin(2.1 * pi * t), 300 - 90 * std::cos(2.1 * pi * t)}; }},
      {"next_viewpoint", [](double t) { return t < 0.5 ? std::pair{500 + 240 * t, 300 + 200 * t} : std::pair{500 + 240 * (1 - t), 300 + 200 * t}; }},
  };
  // From a flick to the 6.5 s a hand took over a stroke in a loaded window.
  for (const double duration : {0.3, 1.2, 6.5})
    for (const auto& [name, at] : strokes) {
      SCOPED_TRACE(name + " drawn in " + std::to_string(duration) + " s");
      EXPECT_EQ(classify(sampled(at, duration, 240.0)), name) << "at 240 Hz";
      EXPECT_EQ(classify(sampled(at, duration, 60.0)), name) << "at 60 Hz";
      EXPECT_EQ(classify(in_bursts(at, duration)), name) << "in bursts of 8";
    }
}

TEST_F(PresentationGestureSet, ItsExamplesTimesAreMadeUpSoNoTimeFeatureIsLearnt) {
  EXPECT_FALSE(set_.recognizer.examples_timed);
  const StrokePoints flick = sampled([](double t) { return std::pair{500.0, 420.0 - 180 * t}; }, 0.3, 240.0);
  EXPECT_EQ(&rubine_for(set_.recognizer, flick), &set_.recognizer.rubine_without_time);
}

}  // namespace
}  // namespace sks::recognition
