#include "systems/studio/studio_history_system.hpp"

#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "engine/input/edit_keys.hpp"
#include "engine/input/input_frame.hpp"
#include "systems/history/skeleton_history_ops.hpp"

namespace sks::systems {

void apply_studio_history(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || world.read_singleton<Skeleton>() == nullptr) return;
  // Not in the middle of an operation: it is undone as a whole once it is done.
  const StructuringGesture* structuring = world.read_singleton<StructuringGesture>();
  const PosturingGesture* posturing = world.read_singleton<PosturingGesture>();
  if ((structuring != nullptr && structuring->active) || (posturing != nullptr && posturing->active)) return;
  for (const input::InputEvent& e : frame->events) {
    const input::EditKey key = input::edit_key(e);
    if (key == input::EditKey::undo) undo_studio_operation(world);
    else if (key == input::EditKey::redo) redo_studio_operation(world);
  }
}

}  // namespace sks::systems
