#include "systems/recognition/protractor.hpp"

#include <gtest/gtest.h>

#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::recognition {
namespace {

using test::circle;
using test::polyline;

TEST(Protractor, NearestTemplateAtAnyRotation) {
  const ProtractorModel m = train_protractor({{polyline({{0, 0}, {50, 80}, {100, 0}})}, {circle(50, 50, 40, 0.0, true)}});
  const ProtractorResult v = classify_protractor(m, polyline({{0, 100}, {80, 50}, {0, 0}}));  // a v turned on its side
  EXPECT_EQ(v.best, 0u);
  EXPECT_NEAR(v.similarity, 1.0, 1e-9);
  EXPECT_EQ(classify_protractor(m, circle(10, 10, 5, 2.0, true)).best, 1u);
}

// As published, Protractor cannot tell an up stroke from a down stroke: the reason the template
// recognizer bounds rotation per class.
TEST(Protractor, OrientationInvarianceConfusesUpAndDown) {
  const ProtractorModel down_only = train_protractor({{polyline({{0, 0}, {0, 100}})}});
  EXPECT_NEAR(classify_protractor(down_only, polyline({{0, 100}, {0, 0}})).similarity, 1.0, 1e-9);
}

}  // namespace
}  // namespace sks::recognition
