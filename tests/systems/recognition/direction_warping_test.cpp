#include "systems/recognition/direction_warping.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/systems/recognition/synthetic_strokes.hpp"

namespace sks::recognition {
namespace {

using test::Corner;
using test::polyline;

constexpr double none = 1e9;  // a give-up limit that is never reached

// An L whose corner lies at `share` of its path: right, then down.
StepVector ell(double share) {
  const double total = 200.0;
  return make_step_vector(polyline({{0, 0}, {share * total, 0}, {share * total, (1.0 - share) * total}}, 40));
}

// The cost of matching step i with step i only, the path warping improves on.
double diagonal_cost(const StepVector& a, const StepVector& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < template_points - 1; ++i) sum += 1.0 - (a[2 * i] * b[2 * i] + a[2 * i + 1] * b[2 * i + 1]);
  return sum / static_cast<double>(template_points - 1);
}

TEST(DirectionWarping, AStrokeMatchesItselfAtNoCost) {
  const StepVector a = ell(0.5);
  EXPECT_NEAR(direction_warping(a, a, {}, none), 0.0, 1e-12);
}

TEST(DirectionWarping, ACornerThatComesLaterIsMetByWarping) {
  const StepVector early = ell(0.45), late = ell(0.55);
  const double warped = direction_warping(early, late, {}, none);
  EXPECT_LT(warped, 0.5 * diagonal_cost(early, late));
  EXPECT_NEAR(warped, direction_warping(late, early, {}, none), 1e-12);  // no rotation: symmetric
}

TEST(DirectionWarping, OppositeStrokesCostTheMost) {
  const StepVector right = make_step_vector(polyline({{0, 0}, {100, 0}}, 30));
  const StepVector left = make_step_vector(polyline({{100, 0}, {0, 0}}, 30));
  EXPECT_NEAR(direction_warping(right, left, {}, none), 2.0, 1e-12);
}

TEST(DirectionWarping, TheStoredStrokeIsTurnedByTheRotation) {
  const StepVector right = make_step_vector(polyline({{0, 0}, {100, 0}, {100, 50}}, 30));
  const StepVector down = make_step_vector(polyline({{0, 0}, {0, 100}, {-50, 100}}, 30));  // the same turned 90 degrees (y down)
  EXPECT_GT(direction_warping(right, down, {}, none), 0.9);
  EXPECT_NEAR(direction_warping(right, down, {0.0, 1.0}, none), 0.0, 1e-9);
}

TEST(DirectionWarping, GivingUpReturnsMoreThanTheLimitAndNeverChangesAResultBelowIt) {
  const StepVector early = ell(0.3), late = ell(0.7);
  const double exact = direction_warping(early, late, {}, none);
  EXPECT_GT(direction_warping(early, late, {}, 0.5 * exact), 0.5 * exact);
  EXPECT_EQ(direction_warping(early, late, {}, 1.01 * exact), exact);
}

TEST(DirectionWarping, AStrokeOfZeroLengthMatchesNothing) {
  const StepVector dot = make_step_vector({{5, 5, 0}, {5, 5, 10}});
  EXPECT_NEAR(direction_warping(dot, ell(0.5), {}, none), 1.0, 1e-12);
}

TEST(DirectionWarping, BestRotationOfAFit) {
  const Rotation r = best_rotation({0.0, 2.0});
  EXPECT_NEAR(r.cos, 0.0, 1e-15);
  EXPECT_NEAR(r.sin, 1.0, 1e-15);
  const Rotation degenerate = best_rotation({0.0, 0.0});
  EXPECT_EQ(degenerate.cos, 1.0);
  EXPECT_EQ(degenerate.sin, 0.0);
}

}  // namespace
}  // namespace sks::recognition
