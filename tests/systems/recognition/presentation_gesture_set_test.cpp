// The shipped presentation gesture set (assets/gestures/presentation.json, trained from the
// generated examples beside it): ideal strokes of every class are recognised, the
// orientation-sensitive pairs are told apart, and a scribble is rejected.

#include <cmath>
#include <string>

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

}  // namespace
}  // namespace sks::recognition
