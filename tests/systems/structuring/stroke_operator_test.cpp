#include "systems/structuring/stroke_operator.hpp"

#include <gtest/gtest.h>

#include "systems/contour/contour_extraction.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::contour {
namespace {

// The initial oval's top is at y = 270 above its centre (640, 360); its radius there is 90, so
// its band is 0.15 * 90 = 13.5 px on each side.
class StrokeOperatorChoice : public ::testing::Test {
 protected:
  SkeletonField oval_{initial_skeleton()};
};

// A straight part of weight `w` along y = 360, 12 weights long about x = 640, and its contour.
struct ThinPart {
  explicit ThinPart(float w) : field(skeleton(w)) { contour.loops = extract_contour(field, contour.spacing); }
  static Skeleton skeleton(float w) {
    Skeleton s;
    s.nodes = {{{640.0f - 6.0f * w, 360.0f}, w}, {{640.0f + 6.0f * w, 360.0f}, w}};
    s.edges = {{0, 1, 0}};
    return s;
  }
  SkeletonField field;
  Contour contour;
};

TEST_F(StrokeOperatorChoice, InsideStartsStructuringWithTheLocalThickness) {
  const OperatorChoice c = choose_operator(oval_, nullptr, {640, 320});
  EXPECT_EQ(c.op, StrokeOperator::structuring);
  EXPECT_NEAR(c.distance, 50.0f, 1.0f) << "50 px below the top";
  EXPECT_EQ(c.snapped, glm::vec2(640, 320));
}

TEST_F(StrokeOperatorChoice, NearTheContourOnEitherSideStartsPosturingOnTheContour) {
  for (const float y : {282.0f, 273.0f, 267.0f, 258.0f}) {
    const OperatorChoice c = choose_operator(oval_, nullptr, {640, y});
    EXPECT_EQ(c.op, StrokeOperator::posturing) << y;
    EXPECT_NEAR(c.snapped.x, 640.0f, 0.1f);
    EXPECT_NEAR(c.snapped.y, 270.0f, 0.2f) << "drawn to the contour";
    EXPECT_NEAR(oval_.value(glm::dvec2(c.snapped)), iso_value, 1e-3);
  }
}

TEST_F(StrokeOperatorChoice, TheBandGrowsWithThePartAndIsNeverNarrowerThanTenPixels) {
  EXPECT_NEAR(posturing_band(oval_, {640.0, 270.0}), 13.5, 0.3);
  const ThinPart wide(200.0f);
  EXPECT_NEAR(posturing_band(wide.field, {640.0, 160.0}), 30.0, 0.3);
  const ThinPart thin(8.0f);
  EXPECT_DOUBLE_EQ(posturing_band(thin.field, {640.0, 352.0}), least_posturing_band);
}

TEST_F(StrokeOperatorChoice, TheAxisOfAThinPartStillGrowsADetail) {
  const ThinPart thin(12.0f);  // the band would cover the whole part: inside it is its outer half
  EXPECT_EQ(choose_operator(thin.field, &thin.contour, {640, 360}).op, StrokeOperator::structuring) << "on the axis";
  EXPECT_EQ(choose_operator(thin.field, &thin.contour, {640, 356}).op, StrokeOperator::structuring) << "4 px off it";
  EXPECT_EQ(choose_operator(thin.field, &thin.contour, {640, 351}).op, StrokeOperator::posturing) << "3 px in";
}

TEST_F(StrokeOperatorChoice, BeyondTheFieldsReachNextToAThinPartTheContourMeasures) {
  const ThinPart thin(4.0f);  // its field reaches 4 px out of the contour; the band 10
  const glm::vec2 seven_out{640, 349};
  EXPECT_EQ(choose_operator(thin.field, nullptr, seven_out).op, StrokeOperator::removal) << "nothing to measure with";
  const OperatorChoice c = choose_operator(thin.field, &thin.contour, seven_out);
  EXPECT_EQ(c.op, StrokeOperator::posturing);
  EXPECT_NEAR(c.distance, 7.0f, 0.5f);
  EXPECT_NEAR(c.snapped.y, 356.0f, 0.3f) << "drawn to the contour";
  EXPECT_EQ(choose_operator(thin.field, &thin.contour, {640, 340}).op, StrokeOperator::removal) << "16 px out";
}

TEST_F(StrokeOperatorChoice, FartherOutsideStartsMaterialRemoval) {
  EXPECT_EQ(choose_operator(oval_, nullptr, {640, 250}).op, StrokeOperator::removal) << "20 px out";
  EXPECT_EQ(choose_operator(oval_, nullptr, {100, 100}).op, StrokeOperator::removal) << "beyond the field's reach";
  EXPECT_EQ(choose_operator(SkeletonField(Skeleton{}), nullptr, {640, 360}).op, StrokeOperator::removal) << "no shape at all";
}

}  // namespace
}  // namespace sks::contour
