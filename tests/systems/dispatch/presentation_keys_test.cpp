#include "systems/dispatch/presentation_keys.hpp"

#include <gtest/gtest.h>

#include "components/automatic_layout.hpp"
#include "components/layout_request.hpp"
#include "components/presentation_mode.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/keys.hpp"

namespace sks::systems {
namespace {

void press(ecs::World& world, std::int32_t key) {
  input::InputEvent e;
  e.kind = input::EventKind::key_down;
  e.key = key;
  world.singleton<input::InputFrame>().events.push_back(e);
}

const LayoutRequest* asked(const ecs::World& world) {
  const ecs::Pool<LayoutRequest>* pool = world.find_pool<LayoutRequest>();
  return pool == nullptr || pool->empty() ? nullptr : &pool->read_at(0);
}

TEST(PresentationKeys, LAsksTheLayoutToStartWithoutRunningIt) {
  ecs::World world;
  press(world, 'L');
  apply_presentation_keys(world);
  ASSERT_NE(asked(world), nullptr);
  EXPECT_EQ(asked(world)->action, LayoutAction::start);
  EXPECT_EQ(world.find_pool<LayoutRequest>()->entities().front(), world.find_pool<PresentationMode>()->entities().front())
      << "the request lives on the state machine's entity: no entity is made for it";
  EXPECT_EQ(world.read_singleton<AutomaticLayout>(), nullptr) << "the layout's own system starts it";
  EXPECT_EQ(world.read_singleton<PresentationMode>()->state, PresentationState::automatic_layout);
}

TEST(PresentationKeys, LAgainInTheSameTickTakesTheStartBack) {
  ecs::World world;
  press(world, 'L');
  press(world, 'L');
  apply_presentation_keys(world);
  ASSERT_NE(asked(world), nullptr);
  EXPECT_EQ(asked(world)->action, LayoutAction::stop);
  EXPECT_EQ(world.find_pool<LayoutRequest>()->size(), 1u);
  EXPECT_EQ(world.read_singleton<PresentationMode>()->state, PresentationState::viewing);
}

TEST(PresentationKeys, LWhileTheLayoutRunsAsksItToStop) {
  ecs::World world;
  world.singleton<AutomaticLayout>().phase = LayoutPhase::running;
  press(world, 'L');
  apply_presentation_keys(world);
  ASSERT_NE(asked(world), nullptr);
  EXPECT_EQ(asked(world)->action, LayoutAction::stop);
  EXPECT_TRUE(world.read_singleton<AutomaticLayout>()->running()) << "until the layout takes the request";
}

TEST(PresentationKeys, EscapeReturnsToViewing) {
  ecs::World world;
  world.singleton<PresentationMode>().state = PresentationState::inflation;
  press(world, input::key::escape);
  apply_presentation_keys(world);
  EXPECT_EQ(world.read_singleton<PresentationMode>()->state, PresentationState::viewing);
  EXPECT_EQ(world.read_singleton<PresentationMode>()->feedback, "nothing selected");
}

}  // namespace
}  // namespace sks::systems
