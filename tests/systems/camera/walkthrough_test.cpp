#include "systems/camera/walkthrough.hpp"

#include <gtest/gtest.h>

#include "components/camera_move_request.hpp"
#include "components/presentation_camera.hpp"
#include "components/viewpoint.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/keys.hpp"
#include "systems/camera/camera_system.hpp"

namespace sks::systems {
namespace {

ecs::World three_viewpoints() {
  ecs::World world;
  for (std::uint32_t order = 0; order < 3; ++order) {
    Viewpoint v;
    v.order = order;
    v.position = {100.0f * static_cast<float>(order), 10.0f, 50.0f};
    world.emplace<Viewpoint>(world.create(), v);
  }
  move_camera(world);  // at the first
  return world;
}

void press(ecs::World& world, std::int32_t key) {
  input::InputEvent e;
  e.kind = input::EventKind::key_down;
  e.key = key;
  world.singleton<input::InputFrame>().events.push_back(e);
}

TEST(Walkthrough, ARequestStartsAMoveThereAndIsTaken) {
  ecs::World world = three_viewpoints();
  const ecs::Entity asker = world.create();
  world.emplace<CameraMoveRequest>(asker, CameraMoveRequest{2, false, {}});
  walk_viewpoints(world);
  const PresentationCamera& camera = *world.read_singleton<PresentationCamera>();
  EXPECT_TRUE(camera.moving());
  EXPECT_EQ(camera.viewpoint, 2u);
  EXPECT_EQ(world.find_read<CameraMoveRequest>(asker), nullptr) << "taken in the tick it was asked";
  walk_viewpoints(world);
  EXPECT_EQ(world.read_singleton<PresentationCamera>()->move_tick, 0u) << "nothing asked again: the move is not restarted";
}

TEST(Walkthrough, ARequestGoesBeforeTheKeysOfItsTick) {
  ecs::World world = three_viewpoints();
  world.emplace<CameraMoveRequest>(world.create(), CameraMoveRequest{1, false, {}});
  press(world, input::key::right);
  walk_viewpoints(world);
  EXPECT_EQ(world.read_singleton<PresentationCamera>()->viewpoint, 2u) << "the key goes on from where the request went";
}

TEST(Walkthrough, KeysWalkAndWrapAround) {
  ecs::World world = three_viewpoints();
  press(world, input::key::left);
  walk_viewpoints(world);
  EXPECT_EQ(world.read_singleton<PresentationCamera>()->viewpoint, 2u);
  world.singleton<input::InputFrame>().events.clear();
  press(world, input::key::home);
  walk_viewpoints(world);
  EXPECT_EQ(world.read_singleton<PresentationCamera>()->viewpoint, 0u);
}

}  // namespace
}  // namespace sks::systems
