#include "systems/history/skeleton_history_ops.hpp"

#include <utility>

#include "components/skeleton_history.hpp"
#include "systems/history/undo_list.hpp"

namespace sks::systems {

namespace {

// Puts `entry`'s skeleton in place and keeps the current one in the entry, for the step back. The
// revision keeps counting up, so the contour always sees a new one.
bool step_to(Skeleton& current, Skeleton* entry) {
  if (entry == nullptr) return false;
  const std::uint32_t revision = current.revision + 1;
  std::swap(current, *entry);
  current.revision = revision;
  return true;
}

UndoList<Skeleton> operations(SkeletonHistory& history) { return {history.skeletons, history.applied}; }

}  // namespace

void record_studio_operation(ecs::World& world, const Skeleton& before) {
  operations(world.singleton<SkeletonHistory>()).push(before, max_undo_operations, [](const Skeleton&, bool) {});
}

bool undo_studio_operation(ecs::World& world) {
  SkeletonHistory& history = world.singleton<SkeletonHistory>();
  return step_to(world.singleton<Skeleton>(), operations(history).undo());
}

bool redo_studio_operation(ecs::World& world) {
  SkeletonHistory& history = world.singleton<SkeletonHistory>();
  return step_to(world.singleton<Skeleton>(), operations(history).redo());
}

}  // namespace sks::systems
