#include "systems/layout/layout_forces.hpp"

#include <gtest/gtest.h>

namespace sks::layout {
namespace {

std::vector<std::int8_t> undecided(std::size_t n) { return std::vector<std::int8_t>(n * n, 0); }

std::vector<LayoutBody> bodies(std::initializer_list<double> importances) {
  std::vector<LayoutBody> out;
  std::uint32_t e = 0;
  for (const double i : importances) {
    LayoutBody b;
    b.entity = ecs::Entity{e++, 0};
    b.importance = i;
    out.push_back(b);
  }
  return out;
}

TEST(LayoutForces, AnUnimportantOccluderLeansOutOfTheWayAndShrinks) {
  const std::vector<LayoutBody> b = bodies({9, 1});
  // Body 1 hides 40% of body 0 and sits to its right on the screen.
  const std::vector<double> occlusion = {0, 0, 0.4, 0};
  const std::vector<glm::dvec2> centroids = {{600, 300}, {700, 300}};
  std::vector<std::int8_t> sides = undecided(2);
  const std::vector<BodyForce> f = occlusion_forces(b, occlusion, centroids, {1.0, 0.0}, sides);
  EXPECT_EQ(sides[1 * 2 + 0], 1) << "decided, for the next ticks";
  EXPECT_EQ(sides[0 * 2 + 1], 0) << "0 does not hide 1";
  EXPECT_GT(f[1].lean.x, 0.0) << "toward the camera's right";
  EXPECT_EQ(f[1].lean.y, 0.0);
  EXPECT_LT(f[1].stretch, 0.0);
  EXPECT_EQ(f[0].lean, glm::dvec2(0.0)) << "nothing pushes the important one sideways";
  EXPECT_GT(f[0].stretch, 0.0) << "it grows a little";
  EXPECT_LT(f[0].stretch, -f[1].stretch);
}

TEST(LayoutForces, TheSideFollowsTheScreenAndTheCameraRight) {
  const std::vector<LayoutBody> b = bodies({9, 1});
  const std::vector<double> occlusion = {0, 0, 0.4, 0};
  const std::vector<glm::dvec2> left = {{600, 300}, {500, 300}};
  const glm::dvec2 right{0.6, -0.8};
  std::vector<std::int8_t> sides = undecided(2);
  const std::vector<BodyForce> f = occlusion_forces(b, occlusion, left, right, sides);
  EXPECT_LT(f[1].lean.x * right.x + f[1].lean.y * right.y, 0.0);
  EXPECT_NEAR(f[1].lean.x * right.y - f[1].lean.y * right.x, 0.0, 1e-12) << "along the right vector";
}

TEST(LayoutForces, AMoreImportantOccluderIsLeftAlone) {
  const std::vector<LayoutBody> b = bodies({2, 9});
  const std::vector<double> occlusion = {0, 0, 0.4, 0};  // 9 hides 2
  const std::vector<glm::dvec2> centroids = {{600, 300}, {700, 300}};
  std::vector<std::int8_t> sides = undecided(2);
  const std::vector<BodyForce> f = occlusion_forces(b, occlusion, centroids, {1.0, 0.0}, sides);
  EXPECT_EQ(f[1].lean, glm::dvec2(0.0));
  EXPECT_EQ(f[0].lean, glm::dvec2(0.0));
  EXPECT_EQ(f[0].stretch, 0.0) << "an unimportant building that hides nothing keeps its height";
}

TEST(LayoutForces, HidingTwoSidesEvenlyLeansNowhere) {
  const std::vector<LayoutBody> b = bodies({8, 8, 1});
  // Body 2 sits between 0 and 1 on the screen and hides the same share of each.
  const std::vector<double> occlusion = {0, 0, 0, 0, 0, 0, 0.3, 0.3, 0};
  const std::vector<glm::dvec2> centroids = {{500, 300}, {700, 300}, {600, 300}};
  std::vector<std::int8_t> sides = undecided(3);
  const std::vector<BodyForce> f = occlusion_forces(b, occlusion, centroids, {1.0, 0.0}, sides);
  EXPECT_NEAR(f[2].lean.x, 0.0, 1e-12);
  EXPECT_LT(f[2].stretch, 0.0) << "it shrinks instead";
}

TEST(LayoutForces, ASideOnceDecidedHoldsWhenTheCentroidsCross) {
  const std::vector<LayoutBody> b = bodies({9, 1});
  const std::vector<double> occlusion = {0, 0, 0.4, 0};
  std::vector<std::int8_t> sides = undecided(2);
  const std::vector<glm::dvec2> right_of = {{600, 300}, {601, 300}}, left_of = {{600, 300}, {599, 300}};
  const double first = occlusion_forces(b, occlusion, right_of, {1.0, 0.0}, sides)[1].lean.x;
  const double then = occlusion_forces(b, occlusion, left_of, {1.0, 0.0}, sides)[1].lean.x;
  EXPECT_GT(first, 0.0);
  EXPECT_EQ(then, first);
}

}  // namespace
}  // namespace sks::layout
