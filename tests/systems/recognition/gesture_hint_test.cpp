#include "systems/recognition/gesture_hint.hpp"

#include <gtest/gtest.h>

#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::recognition {
namespace {

using test::circle;
using test::polyline;

TEST(GestureHint, PrefixCutsThePathAtItsShare) {
  const StrokePoints p = stroke_prefix({{0, 0, 0}, {10, 0, 10}, {10, 10, 20}}, 0.75);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[2].x, 10.0);
  EXPECT_DOUBLE_EQ(p[2].y, 5.0);
  EXPECT_DOUBLE_EQ(p[2].t_ms, 15.0);
  EXPECT_EQ(stroke_prefix({{0, 0, 0}, {10, 0, 10}}, 1.0).size(), 2u);
}

TEST(GestureHint, HalfAStrokeNamesItsGestureAndHowMuchIsDrawn) {
  std::vector<std::vector<StrokePoints>> classes(3);
  for (std::uint64_t e = 1; e <= 3; ++e) {
    classes[0].push_back(polyline({{0, 0}, {50, 80}, {100, 0}}, 10, 2.0, e));        // v
    classes[1].push_back(circle(50, 50, 40, 0.0, true, 40, 2.0, e));                  // clockwise circle
    classes[2].push_back(polyline({{0, 0}, {100, 0}, {100, 100}}, 10, 2.0, e));      // right, then down
  }
  const TemplateModel templates = train_templates(classes);
  const PrefixModel m = train_prefixes(classes, templates);
  const GestureHint v = hint_for_partial_stroke(m, stroke_prefix(polyline({{0, 0}, {50, 80}, {100, 0}}, 10, 2.0, 9), 0.7));
  EXPECT_EQ(v.best, 0u);
  EXPECT_TRUE(v.available);
  EXPECT_NEAR(v.drawn, 0.7, 0.15);
  EXPECT_GT(v.confidence, 0.0);
  const GestureHint c = hint_for_partial_stroke(m, stroke_prefix(circle(50, 50, 40, 0.0, true, 40, 2.0, 9), 0.5));
  EXPECT_EQ(c.best, 1u);
  EXPECT_TRUE(c.available);
}

TEST(GestureHint, NoHintForASingleSampleOrOneClass) {
  const std::vector<std::vector<StrokePoints>> one = {{polyline({{0, 0}, {100, 0}})}};
  const PrefixModel m = train_prefixes(one, train_templates(one));
  EXPECT_FALSE(hint_for_partial_stroke(m, {{1, 1, 0}}).available);
  EXPECT_FALSE(hint_for_partial_stroke(m, polyline({{0, 0}, {60, 0}})).available);
}

}  // namespace
}  // namespace sks::recognition
