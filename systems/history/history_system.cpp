#include "systems/history/history_system.hpp"

#include "engine/input/input_frame.hpp"
#include "systems/history/edit_history_ops.hpp"

namespace sks::systems {

void apply_history_keys(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr) return;
  for (const input::InputEvent& e : frame->events) {
    if (e.kind != input::EventKind::key_down || (e.mods & input::key_mod::ctrl) == 0) continue;
    const bool shift = (e.mods & input::key_mod::shift) != 0;
    if (e.key == 'Z' && !shift) undo_edit(world);
    else if ((e.key == 'Z' && shift) || e.key == 'Y') redo_edit(world);
  }
}

}  // namespace sks::systems
