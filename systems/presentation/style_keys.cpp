#include "systems/presentation/style_keys.hpp"

#include "components/presentation_style.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/keys.hpp"

namespace sks::systems {

void cycle_style_by_keys(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr) return;
  for (const input::InputEvent& e : frame->events)
    if (e.kind == input::EventKind::key_down && e.key == 'V' && (e.mods & (input::key_mod::ctrl | input::key_mod::alt)) == 0)
      ++world.singleton<PresentationStyle>().steps;
}

}  // namespace sks::systems
