#include "systems/contour/studio_history_system.hpp"

#include "components/skeleton_history.hpp"
#include "components/structuring_gesture.hpp"
#include "engine/input/input_frame.hpp"

namespace sks::systems {

namespace {

// Moves the current skeleton onto `to` and takes the last of `from` in its place. The revision
// keeps counting up, so the contour always sees a new one.
void step(Skeleton& current, std::vector<Skeleton>& from, std::vector<Skeleton>& to) {
  if (from.empty()) return;
  const std::uint32_t revision = current.revision + 1;
  to.push_back(current);
  current = from.back();
  from.pop_back();
  current.revision = revision;
}

}  // namespace

void record_studio_operation(ecs::World& world, const Skeleton& before) {
  SkeletonHistory& history = world.singleton<SkeletonHistory>();
  history.undo.push_back(before);
  history.redo.clear();
}

void apply_studio_history(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || world.read_singleton<Skeleton>() == nullptr) return;
  const StructuringGesture* gesture = world.read_singleton<StructuringGesture>();
  if (gesture != nullptr && gesture->active) return;
  for (const input::InputEvent& e : frame->events) {
    if (e.kind != input::EventKind::key_down || (e.mods & input::key_mod::ctrl) == 0) continue;
    const bool shift = (e.mods & input::key_mod::shift) != 0;
    SkeletonHistory& history = world.singleton<SkeletonHistory>();
    Skeleton& skeleton = world.singleton<Skeleton>();
    if (e.key == 'Z' && !shift) step(skeleton, history.undo, history.redo);
    else if ((e.key == 'Z' && shift) || e.key == 'Y') step(skeleton, history.redo, history.undo);
  }
}

}  // namespace sks::systems
