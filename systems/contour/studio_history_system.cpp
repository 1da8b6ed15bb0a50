#include "systems/contour/studio_history_system.hpp"

#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "engine/input/input_frame.hpp"
#include "systems/contour/skeleton_history_ops.hpp"

namespace sks::systems {

void apply_studio_history(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || world.read_singleton<Skeleton>() == nullptr) return;
  const StructuringGesture* gesture = world.read_singleton<StructuringGesture>();
  if (gesture != nullptr && gesture->active) return;
  for (const input::InputEvent& e : frame->events) {
    if (e.kind != input::EventKind::key_down || (e.mods & input::key_mod::ctrl) == 0) continue;
    const bool shift = (e.mods & input::key_mod::shift) != 0;
    if (e.key == 'Z' && !shift) undo_studio_operation(world);
    else if ((e.key == 'Z' && shift) || e.key == 'Y') redo_studio_operation(world);
  }
}

}  // namespace sks::systems
