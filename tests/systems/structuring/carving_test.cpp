#include "systems/structuring/carving.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "systems/contour/contour_extraction.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::contour {
namespace {

class Carving : public ::testing::Test {
 protected:
  void SetUp() override { oval_.loops = extract_contour(field_, oval_.spacing); }
  SkeletonField field_{initial_skeleton()};
  Contour oval_;
};

TEST_F(Carving, TheCutIsAsWideAsTheGapToThePosturingBandWithinBounds) {
  // The oval's top is at y = 270; its posturing band reaches 13.5 px out of it.
  EXPECT_NEAR(carving_width(field_, oval_, {640, 236.5f}), 20.0f, 0.5f);
  EXPECT_FLOAT_EQ(carving_width(field_, oval_, {640, 252}), least_carving_width)
      << "never thinner than the least carving width";
  EXPECT_FLOAT_EQ(carving_width(field_, oval_, {640, 0}), 45.0f) << "never wider than half the largest weight";
  EXPECT_FALSE(nearest_on_contour(Contour{}, {0, 0}).found);
}

TEST_F(Carving, ACutStartsHeadingForTheContour) {
  const BranchGesture g = begin_carving(field_, oval_, {640, 200});
  ASSERT_EQ(g.anchored.size(), 1u);
  EXPECT_NEAR(g.direction.x, 0.0f, 0.05f);
  EXPECT_NEAR(g.direction.y, 1.0f, 0.01f) << "straight down into the oval";
  EXPECT_NEAR(g.anchored[0].weight, 45.0f, 0.01f);
  EXPECT_FLOAT_EQ(g.tip.weight, 45.0f * 0.9f);
  EXPECT_TRUE(begin_carving(field_, Contour{}, {0, 0}).anchored.empty()) << "no shape, no cut";
}

TEST_F(Carving, ACutGoesOnAlongItsChain) {
  BranchGesture g = begin_carving(field_, oval_, {640, 250});
  g.anchored.push_back({{700, 250}, 10});
  EXPECT_NEAR(carving_direction(g).x, 1.0f, 1e-5f);
  EXPECT_NEAR(carving_direction(g).y, 0.0f, 1e-5f);
}

}  // namespace
}  // namespace sks::contour
