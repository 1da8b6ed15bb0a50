#include "systems/camera/camera_system.hpp"

#include <gtest/gtest.h>

#include "components/presentation_camera.hpp"
#include "components/viewpoint.hpp"
#include "systems/camera/quaternion_slerp.hpp"

namespace sks::systems {
namespace {

void add_viewpoint(ecs::World& world, std::uint32_t order, glm::vec3 position, double yaw) {
  Viewpoint v;
  v.order = order;
  v.position = position;
  v.orientation = glm::quat(glm::angleAxis(yaw, glm::dvec3(0, 1, 0)));
  world.emplace<Viewpoint>(world.create(), v);
}

ecs::World site() {
  ecs::World world;
  add_viewpoint(world, 1, {100, 20, 0}, 1.5);  // out of order: order decides, not entity creation
  add_viewpoint(world, 0, {0, 10, 50}, 0.0);
  return world;
}

TEST(CameraSystem, StartsAtTheFirstViewpoint) {
  ecs::World world = site();
  move_camera(world);
  const PresentationCamera& c = *world.read_singleton<PresentationCamera>();
  EXPECT_EQ(c.position, glm::vec3(0, 10, 50));
  EXPECT_FALSE(c.moving());
  EXPECT_EQ(viewpoint_count(world), 2u);
}

TEST(CameraSystem, AMoveIsEasedAndEndsExactlyOnTheViewpoint) {
  ecs::World world = site();
  move_camera(world);
  start_camera_move(world, 1);
  std::vector<float> xs;
  for (std::uint32_t t = 0; t < camera_move_ticks; ++t) {
    move_camera(world);
    xs.push_back(world.read_singleton<PresentationCamera>()->position.x);
  }
  const PresentationCamera& c = *world.read_singleton<PresentationCamera>();
  EXPECT_FALSE(c.moving());
  EXPECT_EQ(c.position, glm::vec3(100, 20, 0));
  EXPECT_EQ(c.viewpoint, 1u);
  EXPECT_LT(xs.front(), 0.1f) << "eased in";
  EXPECT_GT(xs[camera_move_ticks / 2 - 1], 30.0f);
  EXPECT_LT(xs[camera_move_ticks / 2 - 1], 70.0f);
  EXPECT_GT(xs[camera_move_ticks - 2], 99.9f) << "eased out";
  for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_GE(xs[i], xs[i - 1]);
  const glm::dquat mid = camera::slerp(glm::dquat(1, 0, 0, 0), glm::angleAxis(1.5, glm::dvec3(0, 1, 0)), 0.5);
  EXPECT_NEAR(camera::rotation_angle(mid, glm::angleAxis(0.75, glm::dvec3(0, 1, 0))), 0.0, 1e-7);
}

TEST(CameraSystem, AMoveDuringAMoveStartsFromWhereTheCameraIs) {
  ecs::World world = site();
  move_camera(world);
  start_camera_move(world, 1);
  for (int t = 0; t < 30; ++t) move_camera(world);
  const glm::vec3 there = world.read_singleton<PresentationCamera>()->position;
  start_camera_move(world, 2);  // wraps to viewpoint 0
  EXPECT_EQ(world.read_singleton<PresentationCamera>()->viewpoint, 0u);
  move_camera(world);
  const glm::vec3 next = world.read_singleton<PresentationCamera>()->position;
  EXPECT_NEAR(next.x, there.x, 0.05f) << "no jump";
}

TEST(CameraSystem, NothingWithoutViewpoints) {
  ecs::World world;
  move_camera(world);
  start_camera_move(world, 3);
  EXPECT_EQ(world.read_singleton<PresentationCamera>(), nullptr);
}

}  // namespace
}  // namespace sks::systems
