#include "engine/core/view_volume.hpp"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace sks {
namespace {

// A camera at the origin looking down -z.
const glm::mat4 view_projection = glm::perspective(1.0f, 1.5f, 0.1f, 100.0f);

TEST(ViewVolume, ABoxAheadMayBeSeenOneBehindOrBesideMayNot) {
  EXPECT_TRUE(may_be_seen({0, 0, -10}, {1, 1, 1}, view_projection));
  EXPECT_FALSE(may_be_seen({0, 0, 10}, {1, 1, 1}, view_projection));
  EXPECT_FALSE(may_be_seen({100, 0, -10}, {1, 1, 1}, view_projection));
  EXPECT_TRUE(may_be_seen({0, 0, 10}, {1, 1, 20}, view_projection)) << "one reaching round the camera";
}

TEST(ViewVolume, WithoutDepthOnlyTheSidesCount) {
  EXPECT_FALSE(may_be_seen({0, 0, -500}, {1, 1, 1}, view_projection)) << "beyond the far plane";
  EXPECT_TRUE(may_be_seen({0, 0, -500}, {1, 1, 1}, glm::ortho(-5.0f, 5.0f, -5.0f, 5.0f, 0.1f, 100.0f), false));
}

}  // namespace
}  // namespace sks
