#include "systems/recognition/gesture_recognizer.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::recognition {
namespace {

using test::circle;
using test::polyline;

std::vector<std::vector<StrokePoints>> examples(int per_class, std::uint64_t seed) {
  std::vector<std::vector<StrokePoints>> classes(5);
  for (int e = 0; e < per_class; ++e) {
    const std::uint64_t s = seed * 100 + static_cast<std::uint64_t>(e);
    classes[0].push_back(polyline({{0, 100}, {0, 0}}, 10, 3.0, s));
    classes[1].push_back(polyline({{0, 0}, {0, 100}}, 10, 3.0, s));
    classes[2].push_back(circle(50, 50, 40, 0.0, true, 40, 3.0, s));
    classes[3].push_back(circle(50, 50, 40, 0.0, false, 40, 3.0, s));
    classes[4].push_back(polyline({{0, 0}, {50, 80}, {100, 0}}, 10, 3.0, s));
  }
  return classes;
}

const std::vector<std::string> names = {"up", "down", "clockwise", "anticlockwise", "v"};

TEST(GestureRecognizer, EveryRecognizerNamesTheRightClass) {
  for (const int k : {1, 2, 5}) {
    const GestureRecognizer r = train_recognizer(names, examples(k, 1));
    const auto test = examples(3, 2);
    for (const RecognizerKind kind : {RecognizerKind::templates, RecognizerKind::combined})
      for (std::size_t c = 0; c < test.size(); ++c)
        for (const StrokePoints& s : test[c]) {
          const Recognition result = recognize(r, s, kind);
          EXPECT_EQ(result.best, c) << "k " << k;
          EXPECT_TRUE(result.accepted) << "k " << k << " class " << c;
        }
    if (k >= 2) {
      for (std::size_t c = 0; c < test.size(); ++c) EXPECT_EQ(recognize(r, test[c][0], RecognizerKind::rubine).best, c) << "k " << k;
    }
  }
}

TEST(GestureRecognizer, FusionWeightIsZeroWithOneExamplePerClassAndBoundedOtherwise) {
  EXPECT_EQ(train_recognizer(names, examples(1, 1)).fusion_weight, 0.0);
  const double w = train_recognizer(names, examples(4, 1)).fusion_weight;
  EXPECT_GT(w, 0.0);
  EXPECT_LE(w, 1.0);
}

TEST(GestureRecognizer, RejectsAStrokeOfNoClass) {
  const GestureRecognizer r = train_recognizer(names, examples(4, 1));
  const StrokePoints zigzag = polyline({{0, 0}, {100, 20}, {0, 40}, {100, 60}, {0, 80}}, 10);
  EXPECT_FALSE(recognize(r, zigzag, RecognizerKind::combined).accepted);
  EXPECT_FALSE(recognize(r, zigzag, RecognizerKind::templates).accepted);
}

TEST(GestureRecognizer, SameInputSameResultBits) {
  const GestureRecognizer a = train_recognizer(names, examples(3, 4));
  const GestureRecognizer b = train_recognizer(names, examples(3, 4));
  const StrokePoints s = circle(20, 30, 25, 0.3, true, 33, 2.0, 8);
  const Recognition ra = recognize(a, s, RecognizerKind::combined);
  const Recognition rb = recognize(b, s, RecognizerKind::combined);
  EXPECT_EQ(ra.best, rb.best);
  EXPECT_EQ(ra.score, rb.score);
  EXPECT_EQ(a.fusion_weight, b.fusion_weight);
}

TEST(GestureRecognizer, NamesMustMatchTheClasses) {
  EXPECT_THROW(train_recognizer({"a"}, examples(1, 1)), std::logic_error);
}

}  // namespace
}  // namespace sks::recognition
