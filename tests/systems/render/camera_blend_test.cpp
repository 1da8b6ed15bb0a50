#include "systems/render/camera_blend.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

namespace sks::render {
namespace {

PresentationCamera pose(glm::vec3 position, float yaw_radians, float yfov) {
  PresentationCamera c;
  c.position = position;
  c.orientation = glm::angleAxis(yaw_radians, glm::vec3(0.0f, 1.0f, 0.0f));
  c.yfov = yfov;
  return c;
}

TEST(CameraBlend, TheEndsAreTheTwoPosesAndTheMiddleIsHalfway) {
  const PresentationCamera a = pose({0, 10, 100}, 0.0f, 0.8f);
  PresentationCamera b = pose({20, 10, 80}, 0.6f, 0.6f);
  b.viewpoint = 2;
  EXPECT_EQ(blend_cameras(a, b, 0.0).position, a.position);
  EXPECT_EQ(blend_cameras(a, b, 1.0).position, b.position);
  const PresentationCamera half = blend_cameras(a, b, 0.5);
  EXPECT_FLOAT_EQ(half.position.x, 10.0f);
  EXPECT_FLOAT_EQ(half.yfov, 0.7f);
  EXPECT_NEAR(glm::angle(half.orientation), 0.3f, 1e-5f);
  EXPECT_NEAR(glm::length(half.orientation), 1.0f, 1e-6f);
  EXPECT_EQ(half.viewpoint, 2u) << "everything but the pose from the later tick";
}

TEST(CameraBlend, OrientationsTurnTheShortWayAndFactorsOutsideAreClamped) {
  const PresentationCamera a = pose({0, 0, 0}, 0.1f, 0.8f);
  PresentationCamera b = pose({0, 0, 0}, -0.1f, 0.8f);
  b.orientation = -b.orientation;  // the same rotation, the far side of the quaternion sphere
  EXPECT_NEAR(glm::angle(blend_cameras(a, b, 0.5).orientation), 0.0f, 1e-3f);
  EXPECT_EQ(blend_cameras(a, b, 7.0).position, b.position);
  EXPECT_EQ(blend_cameras(a, b, -1.0).position, a.position);
}

}  // namespace
}  // namespace sks::render
