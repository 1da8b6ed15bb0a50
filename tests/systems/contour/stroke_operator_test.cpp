#include "systems/contour/stroke_operator.hpp"

#include <gtest/gtest.h>

#include "systems/contour/initial_shape.hpp"

namespace sks::contour {
namespace {

// The initial oval's top is at y = 270 above its centre (640, 360).
class StrokeOperatorChoice : public ::testing::Test {
 protected:
  SkeletonField oval_{initial_skeleton()};
};

TEST_F(StrokeOperatorChoice, InsideStartsStructuringWithTheLocalThickness) {
  const OperatorChoice c = choose_operator(oval_, {640, 320});
  EXPECT_EQ(c.op, StrokeOperator::structuring);
  EXPECT_NEAR(c.distance, 50.0f, 1.0f) << "50 px below the top";
  EXPECT_EQ(c.snapped, glm::vec2(640, 320));
}

TEST_F(StrokeOperatorChoice, NearTheContourOnEitherSideStartsPosturingOnTheContour) {
  for (const float y : {273.0f, 267.0f}) {
    const OperatorChoice c = choose_operator(oval_, {640, y});
    EXPECT_EQ(c.op, StrokeOperator::posturing) << y;
    EXPECT_NEAR(c.snapped.x, 640.0f, 0.1f);
    EXPECT_NEAR(c.snapped.y, 270.0f, 0.2f) << "drawn to the contour";
    EXPECT_NEAR(oval_.value(glm::dvec2(c.snapped)), iso_value, 1e-3);
  }
}

TEST_F(StrokeOperatorChoice, FartherOutsideStartsMaterialRemoval) {
  EXPECT_EQ(choose_operator(oval_, {640, 250}).op, StrokeOperator::removal) << "20 px out";
  EXPECT_EQ(choose_operator(oval_, {100, 100}).op, StrokeOperator::removal) << "beyond the field's reach";
  EXPECT_EQ(choose_operator(SkeletonField(Skeleton{}), {640, 360}).op, StrokeOperator::removal) << "no shape at all";
}

}  // namespace
}  // namespace sks::contour
