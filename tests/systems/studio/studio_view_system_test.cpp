#include "systems/studio/studio_view_system.hpp"

#include <gtest/gtest.h>

#include "components/studio_view.hpp"
#include "engine/input/input_frame.hpp"

namespace sks::systems {
namespace {

input::InputEvent key(std::int32_t code, std::uint8_t mods = 0) {
  input::InputEvent e;
  e.kind = input::EventKind::key_down;
  e.key = code;
  e.mods = mods;
  return e;
}

void press(ecs::World& world, std::vector<input::InputEvent> events) {
  world.singleton<input::InputFrame>().events = std::move(events);
  toggle_studio_view(world);
}

TEST(StudioView, DAndWToggleTheirOverlays) {
  ecs::World world;
  world.register_component<input::InputFrame>();
  world.register_component<StudioView>();
  world.singleton<StudioView>();
  press(world, {key('D')});
  EXPECT_TRUE(world.read_singleton<StudioView>()->show_skeleton);
  EXPECT_FALSE(world.read_singleton<StudioView>()->show_codons);
  press(world, {key('W'), key('D')});
  EXPECT_FALSE(world.read_singleton<StudioView>()->show_skeleton);
  EXPECT_TRUE(world.read_singleton<StudioView>()->show_codons);
}

TEST(StudioView, ShortcutsWithModifiersAreLeftAlone) {
  ecs::World world;
  world.register_component<input::InputFrame>();
  world.register_component<StudioView>();
  world.singleton<StudioView>();
  press(world, {key('D', input::key_mod::ctrl), key('W', input::key_mod::alt)});
  EXPECT_FALSE(world.read_singleton<StudioView>()->show_skeleton);
  EXPECT_FALSE(world.read_singleton<StudioView>()->show_codons);
}

}  // namespace
}  // namespace sks::systems
