#include "systems/render/scene_camera.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "components/presentation_camera.hpp"
#include "components/viewpoint.hpp"

namespace sks::render {
namespace {

glm::vec2 screen(const SceneCamera& c, glm::vec3 p) {
  const glm::vec4 q = c.projection * c.view * glm::vec4(p, 1.0f);
  return glm::vec2(q) / q.w;
}

Viewpoint viewpoint(std::uint32_t order, glm::vec3 position) {
  Viewpoint v;
  v.order = order;
  v.position = position;
  v.zfar = 1000.0f;
  return v;
}

TEST(SceneCamera, LooksDownLocalMinusZ) {
  ecs::World world;
  PresentationCamera& camera = world.singleton<PresentationCamera>();
  camera.position = {0, 10, 50};
  camera.orientation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));  // now looking down -x
  const SceneCamera c = scene_camera(world, 16.0f / 9.0f);
  EXPECT_EQ(c.position, camera.position);
  const glm::vec2 ahead = screen(c, {-30, 10, 50});
  EXPECT_NEAR(ahead.x, 0.0f, 1e-5f);
  EXPECT_NEAR(ahead.y, 0.0f, 1e-5f);
  EXPECT_GT(screen(c, {-30, 15, 50}).y, 0.0f) << "+y is up";
  EXPECT_GT(screen(c, {-30, 10, 45}).x, 0.0f) << "-z is to the right when looking down -x";
}

TEST(SceneCamera, WithoutThePresentationCameraTheFirstViewpoint) {
  ecs::World world;
  world.emplace<Viewpoint>(world.create(), viewpoint(1, {0, 0, 5}));
  world.emplace<Viewpoint>(world.create(), viewpoint(0, {0, 0, 9}));
  EXPECT_EQ(scene_camera(world, 1.0f).position, glm::vec3(0, 0, 9));
  EXPECT_EQ(scene_camera(world, 1.0f, 1u).position, glm::vec3(0, 0, 5)) << "a chosen viewpoint";
  world.singleton<PresentationCamera>().position = {1, 2, 3};
  EXPECT_EQ(scene_camera(world, 1.0f).position, glm::vec3(1, 2, 3));
  EXPECT_EQ(scene_camera(world, 1.0f, 1u).position, glm::vec3(0, 0, 5)) << "overrides the camera too";
  EXPECT_THROW(scene_camera(world, 1.0f, 2u), std::runtime_error);
}

TEST(SceneCamera, KeepsTheVerticalFieldOfViewAtAnyAspect) {
  ecs::World world;
  Viewpoint v = viewpoint(0, {0, 0, 0});
  v.yfov = glm::radians(60.0f);
  v.zfar = 0.0f;  // infinite
  world.emplace<Viewpoint>(world.create(), v);
  const glm::vec3 top_edge{0.0f, std::tan(glm::radians(30.0f)) * 10.0f, -10.0f};
  for (const float aspect : {0.5f, 1.0f, 2.0f}) EXPECT_NEAR(screen(scene_camera(world, aspect), top_edge).y, 1.0f, 1e-4f);
}

TEST(SceneCamera, AnEmptyWorldUsesTheCameraDefaults) {
  ecs::World world;
  EXPECT_EQ(scene_camera(world, 1.0f).position, PresentationCamera{}.position);
}

}  // namespace
}  // namespace sks::render
