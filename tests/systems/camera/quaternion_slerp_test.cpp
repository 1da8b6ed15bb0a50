#include "systems/camera/quaternion_slerp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace sks::camera {
namespace {

glm::dquat about_y(double angle) { return glm::angleAxis(angle, glm::dvec3(0, 1, 0)); }

void expect_same_rotation(const glm::dquat& a, const glm::dquat& b, double tolerance) {
  EXPECT_NEAR(rotation_angle(a, b), 0.0, tolerance);
}

TEST(QuaternionSlerp, EndsAndMiddle) {
  const glm::dquat a = about_y(0.2), b = about_y(1.4);
  expect_same_rotation(slerp(a, b, 0.0), a, 1e-7);
  expect_same_rotation(slerp(a, b, 1.0), b, 1e-7);
  expect_same_rotation(slerp(a, b, 0.5), about_y(0.8), 1e-7);
  expect_same_rotation(slerp(a, b, 0.25), about_y(0.5), 1e-7);
}

TEST(QuaternionSlerp, GoesTheShorterWayRound) {
  const glm::dquat a = about_y(0.1), b = about_y(0.3);
  const glm::dquat flipped(-b.w, -b.x, -b.y, -b.z);  // the same rotation
  expect_same_rotation(slerp(a, flipped, 0.5), about_y(0.2), 1e-7);
}

TEST(QuaternionSlerp, UnitLengthAndNearlyEqualRotations) {
  const glm::dquat a = about_y(1.0), b = glm::angleAxis(1.0 + 1e-12, glm::dvec3(0, 1, 0));
  const glm::dquat m = slerp(a, b, 0.5);
  EXPECT_NEAR(m.w * m.w + m.x * m.x + m.y * m.y + m.z * m.z, 1.0, 1e-15);
  const glm::dquat far = slerp(about_y(0.0), glm::angleAxis(3.0, glm::normalize(glm::dvec3(1, 1, 0))), 0.3);
  EXPECT_NEAR(far.w * far.w + far.x * far.x + far.y * far.y + far.z * far.z, 1.0, 1e-15);
  EXPECT_NEAR(rotation_angle(about_y(0.0), far), 0.9, 1e-9);
}

TEST(QuaternionSlerp, ASwingKeepsItsDistanceFromTheCentre) {
  const glm::dvec3 centre{10, 0, 10}, from{110, 20, 10}, to{10, 20, 110};
  const glm::dvec3 mid = swing(centre, from, to, 0.5);
  EXPECT_NEAR(glm::length(mid - centre), glm::length(from - centre), 1e-9);
  EXPECT_NEAR(mid.x, mid.z, 1e-9) << "halfway round";
  const glm::dvec3 end = swing(centre, from, to, 1.0);
  EXPECT_NEAR(glm::length(end - to), 0.0, 1e-9);
  const glm::dvec3 opposite = swing(centre, {110, 0, 10}, {-90, 0, 10}, 0.5);
  EXPECT_NEAR(glm::length(opposite - centre), 100.0, 1e-9);
  EXPECT_NEAR(std::fabs(opposite.z - 10.0), 100.0, 1e-9) << "around, not through";
}

}  // namespace
}  // namespace sks::camera
