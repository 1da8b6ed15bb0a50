#include "systems/studio/studio_view_system.hpp"

#include "components/studio_view.hpp"
#include "engine/input/input_frame.hpp"

namespace sks::systems {

void toggle_studio_view(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr) return;
  constexpr std::uint8_t any_modifier = input::key_mod::ctrl | input::key_mod::alt | input::key_mod::super;
  for (const input::InputEvent& e : frame->events) {
    if (e.kind != input::EventKind::key_down || (e.mods & any_modifier) != 0) continue;
    if (e.key == 'D') {
      StudioView& view = world.singleton<StudioView>();
      view.show_skeleton = !view.show_skeleton;
    } else if (e.key == 'W') {
      StudioView& view = world.singleton<StudioView>();
      view.show_codons = !view.show_codons;
    }
  }
}

}  // namespace sks::systems
