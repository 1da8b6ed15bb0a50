#include "systems/camera/free_orbit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "components/presentation_camera.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/quantize.hpp"

namespace sks::systems {
namespace {

input::InputEvent mouse(input::EventKind kind, float x, float y, std::uint8_t button = 1) {
  input::InputEvent e;
  e.kind = kind;
  e.button = button;
  e.x = input::quantize_position(x);
  e.y = input::quantize_position(y);
  return e;
}

ecs::World with_camera() {
  ecs::World world;
  PresentationCamera& c = world.singleton<PresentationCamera>();
  c.position = {0, 30, 100};
  c.orbit_centre = {0, 0, 0};
  return world;
}

void tick(ecs::World& world, std::vector<input::InputEvent> events) {
  world.singleton<input::InputFrame>().events = std::move(events);
  orbit_camera(world);
}

double elevation_deg(const glm::vec3& p) { return std::atan2(p.y, std::sqrt(p.x * p.x + p.z * p.z)) * 180.0 / 3.14159265358979; }

TEST(FreeOrbit, ARightDragTurnsTheCameraAroundTheCentre) {
  ecs::World world = with_camera();
  const double distance = glm::length(glm::dvec3(world.read_singleton<PresentationCamera>()->position));
  tick(world, {mouse(input::EventKind::mouse_down, 600, 300), mouse(input::EventKind::mouse_move, 700, 300)});
  const PresentationCamera& c = *world.read_singleton<PresentationCamera>();
  EXPECT_NEAR(glm::length(glm::dvec3(c.position)), distance, 1e-3);
  EXPECT_NEAR(std::atan2(c.position.x, c.position.z) * 180.0 / 3.14159265358979, -30.0, 1e-3) << "0.3 degrees a pixel";
  EXPECT_NEAR(c.position.y, 30.0f, 1e-3f);
}

TEST(FreeOrbit, ElevationStaysWithinBounds) {
  ecs::World world = with_camera();
  tick(world, {mouse(input::EventKind::mouse_down, 600, 300), mouse(input::EventKind::mouse_move, 600, 2000)});
  EXPECT_NEAR(elevation_deg(world.read_singleton<PresentationCamera>()->position), 85.0, 1e-3);
  tick(world, {mouse(input::EventKind::mouse_move, 600, -2000)});
  EXPECT_NEAR(elevation_deg(world.read_singleton<PresentationCamera>()->position), 5.0, 1e-3);
}

TEST(FreeOrbit, TheLeftButtonAndMovesWithoutADragDoNothing) {
  ecs::World world = with_camera();
  tick(world, {mouse(input::EventKind::mouse_down, 600, 300, 0), mouse(input::EventKind::mouse_move, 700, 350, 0)});
  EXPECT_EQ(world.read_singleton<PresentationCamera>()->position, glm::vec3(0, 30, 100));
  tick(world, {mouse(input::EventKind::mouse_down, 600, 300), mouse(input::EventKind::mouse_up, 600, 300),
               mouse(input::EventKind::mouse_move, 700, 350)});
  EXPECT_EQ(world.read_singleton<PresentationCamera>()->position, glm::vec3(0, 30, 100));
}

TEST(FreeOrbit, ScrollMovesNearerAndFurther) {
  ecs::World world = with_camera();
  input::InputEvent scroll;
  scroll.kind = input::EventKind::scroll;
  scroll.y = input::quantize_scroll(2.0);
  tick(world, {scroll});
  EXPECT_NEAR(glm::length(glm::dvec3(world.read_singleton<PresentationCamera>()->position)), std::sqrt(30.0 * 30 + 100 * 100) * 0.81, 1e-3);
}

}  // namespace
}  // namespace sks::systems
