#include "systems/building/building_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "tests/systems/building/building_test_support.hpp"

namespace sks::building {
namespace {

TEST(BuildingFrame, AnUprightBoxGivesItsBaseHeightAndHalfWidths) {
  std::vector<glm::vec3> box = test::box_rings(20.0f, 8.0f, 60.0f, 6);
  for (glm::vec3& p : box) p += glm::vec3(100.0f, 2.0f, -50.0f);
  const BuildingFrame f = fit_building_frame(box);
  EXPECT_NEAR(f.base.x, 100.0, 1e-9);
  EXPECT_NEAR(f.base.y, 2.0, 1e-9);
  EXPECT_NEAR(f.base.z, -50.0, 1e-9);
  EXPECT_NEAR(f.height, 60.0, 1e-9);
  EXPECT_NEAR(f.half_across, 10.0, 1e-9) << "across runs along the longer side";
  EXPECT_NEAR(f.half_depth, 4.0, 1e-9);
  EXPECT_NEAR(std::fabs(f.across.x), 1.0, 1e-12);
}

TEST(BuildingFrame, AxesFollowATurnedFootprintAndAreRightHanded) {
  const double turn = 0.6;
  std::vector<glm::vec3> box = test::box_rings(30.0f, 10.0f, 40.0f, 4);
  for (glm::vec3& p : box) {
    const double x = p.x, z = p.z;
    p.x = static_cast<float>(x * std::cos(turn) + z * std::sin(turn));
    p.z = static_cast<float>(-x * std::sin(turn) + z * std::cos(turn));
  }
  const BuildingFrame f = fit_building_frame(box);
  EXPECT_NEAR(std::fabs(f.across.x * std::cos(turn) - f.across.z * std::sin(turn)), 1.0, 1e-6);
  EXPECT_NEAR(f.half_across, 15.0, 1e-4);
  EXPECT_NEAR(f.half_depth, 5.0, 1e-4);
  const glm::dvec3 handed = glm::cross(f.across, f.up) - f.depth;
  EXPECT_NEAR(handed.x * handed.x + handed.y * handed.y + handed.z * handed.z, 0.0, 1e-24);
}

TEST(BuildingFrame, ARoundOrEmptyFootprintStillGivesAFrame) {
  std::vector<glm::vec3> cylinder;
  for (int i = 0; i < 16; ++i) {
    const float angle = static_cast<float>(i) * 0.3927f;
    for (const float y : {0.0f, 10.0f}) cylinder.push_back({std::cos(angle) * 5.0f, y, std::sin(angle) * 5.0f});
  }
  const BuildingFrame round = fit_building_frame(cylinder);
  EXPECT_NEAR(round.height, 10.0, 1e-9);
  EXPECT_NEAR(round.across.x * round.across.x + round.across.z * round.across.z, 1.0, 1e-12);
  EXPECT_EQ(fit_building_frame({}).height, 0.0);
}

TEST(BuildingFrame, LocalCoordinatesOfAPoint) {
  const BuildingFrame f = fit_building_frame(test::box_rings(20.0f, 8.0f, 60.0f, 2));
  const FramePoint top = to_frame(f, {0.0, 60.0, 0.0});
  EXPECT_NEAR(top.level, 1.0, 1e-12);
  EXPECT_NEAR(top.across, 0.0, 1e-12);
  EXPECT_NEAR(to_frame(f, {0.0, 15.0, 0.0}).level, 0.25, 1e-12);
}

}  // namespace
}  // namespace sks::building
