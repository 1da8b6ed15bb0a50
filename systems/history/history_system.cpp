#include "systems/history/history_system.hpp"

#include "engine/input/edit_keys.hpp"
#include "engine/input/input_frame.hpp"
#include "systems/history/edit_history_ops.hpp"

namespace sks::systems {

void apply_history_keys(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr) return;
  for (const input::InputEvent& e : frame->events) {
    const input::EditKey key = input::edit_key(e);
    if (key == input::EditKey::undo) undo_edit(world);
    else if (key == input::EditKey::redo) redo_edit(world);
  }
}

}  // namespace sks::systems
