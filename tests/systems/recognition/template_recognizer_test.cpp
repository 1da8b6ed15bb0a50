#include "systems/recognition/template_recognizer.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::recognition {
namespace {

using test::circle;
using test::polyline;

std::vector<std::vector<StrokePoints>> command_classes(int per_class) {
  std::vector<std::vector<StrokePoints>> classes(4);
  for (int e = 0; e < per_class; ++e) {
    const auto s = static_cast<std::uint64_t>(e + 1);
    classes[0].push_back(polyline({{0, 100}, {0, 0}}, 10, 2.0, s));                    // up
    classes[1].push_back(polyline({{0, 0}, {0, 100}}, 10, 2.0, s));                    // down
    classes[2].push_back(circle(50, 50, 40, 0.0, true, 40, 2.0, s));                   // clockwise
    classes[3].push_back(circle(50, 50, 40, 0.0, false, 40, 2.0, s));                  // anticlockwise
  }
  return classes;
}

TEST(TemplateRecognizer, KeepsUpApartFromDownAndClockwiseFromAnticlockwise) {
  const TemplateModel m = train_templates(command_classes(1));
  for (const TemplateClass& c : m.classes) EXPECT_FALSE(c.rotation_invariant);
  EXPECT_EQ(classify_template(m, make_stroke_shape(polyline({{3, 90}, {0, 5}}, 12, 1.0, 9))).best, 0u);
  EXPECT_EQ(classify_template(m, make_stroke_shape(polyline({{3, 5}, {0, 90}}, 12, 1.0, 9))).best, 1u);
  // Started at another point of the circle: a rotation of 90 degrees, still the same direction.
  EXPECT_EQ(classify_template(m, make_stroke_shape(circle(80, 60, 30, 1.2, true, 50, 1.0, 5))).best, 2u);
  EXPECT_EQ(classify_template(m, make_stroke_shape(circle(80, 60, 30, 1.2, false, 50, 1.0, 5))).best, 3u);
}

TEST(TemplateRecognizer, AClassDrawnInSeveralOrientationsIsMatchedAtAnyRotation) {
  std::vector<std::vector<StrokePoints>> classes(2);
  classes[0] = {polyline({{0, 0}, {50, 80}, {100, 0}}), polyline({{0, 100}, {80, 50}, {0, 0}})};  // v, v turned
  classes[1] = {circle(50, 50, 40, 0.0, true), circle(50, 50, 40, 0.0, true, 40, 2.0, 3)};
  const TemplateModel m = train_templates(classes);
  EXPECT_TRUE(m.classes[0].rotation_invariant);
  EXPECT_FALSE(m.classes[1].rotation_invariant);
  // A v opening to the right: neither stored orientation, matched by rotation.
  const TemplateResult r = classify_template(m, make_stroke_shape(polyline({{100, 0}, {20, 50}, {100, 100}})));
  EXPECT_EQ(r.best, 0u);
  EXPECT_LT(r.distance, 1e-6);
}

TEST(TemplateRecognizer, RejectsAShapeFarFromEveryTemplate) {
  const TemplateModel m = train_templates(command_classes(4));
  EXPECT_GT(m.within_class_distance, 0.0);
  EXPECT_TRUE(classify_template(m, make_stroke_shape(polyline({{0, 100}, {0, 0}}, 10, 2.0, 77))).accepted);
  const StrokePoints zigzag = polyline({{0, 0}, {100, 20}, {0, 40}, {100, 60}, {0, 80}}, 10);
  EXPECT_FALSE(classify_template(m, make_stroke_shape(zigzag)).accepted);
}

TEST(TemplateRecognizer, RejectionWithOneExamplePerClassUsesTheDistanceBetweenClasses) {
  const TemplateModel m = train_templates(command_classes(1));
  EXPECT_EQ(m.within_class_distance, 0.0);
  EXPECT_GT(m.between_class_distance, 0.0);
  EXPECT_DOUBLE_EQ(template_rejection_limit(m), template_between_factor * m.between_class_distance);
}

TEST(TemplateRecognizer, PairwiseDistancesAgreeWithShapeDistance) {
  const auto classes = command_classes(2);
  std::vector<std::vector<StrokeShape>> shapes;
  for (const auto& list : classes) {
    auto& out = shapes.emplace_back();
    for (const StrokePoints& s : list) out.push_back(make_stroke_shape(s));
  }
  std::vector<double> pairwise;
  const TemplateModel m = train_template_shapes(shapes, &pairwise);
  ASSERT_EQ(pairwise.size(), 64u);
  EXPECT_NEAR(pairwise[0 * 8 + 5], shape_distance(shapes[2][1], shapes[0][0], m.classes[2].rotation_invariant), 1e-12);
}

TEST(TemplateRecognizer, RefusesAnEmptyClass) {
  EXPECT_THROW(train_templates({}), std::logic_error);
  EXPECT_THROW(train_templates({{polyline({{0, 0}, {1, 1}})}, {}}), std::logic_error);
}

}  // namespace
}  // namespace sks::recognition
