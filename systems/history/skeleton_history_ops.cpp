#include "systems/history/skeleton_history_ops.hpp"

#include <vector>

#include "components/skeleton_history.hpp"

namespace sks::systems {

namespace {

// Moves the current skeleton onto `to` and takes the last of `from` in its place. The revision
// keeps counting up, so the contour always sees a new one.
bool step(Skeleton& current, std::vector<Skeleton>& from, std::vector<Skeleton>& to) {
  if (from.empty()) return false;
  const std::uint32_t revision = current.revision + 1;
  to.push_back(current);
  current = from.back();
  from.pop_back();
  current.revision = revision;
  return true;
}

}  // namespace

void record_studio_operation(ecs::World& world, const Skeleton& before) {
  SkeletonHistory& history = world.singleton<SkeletonHistory>();
  history.undo.push_back(before);
  history.redo.clear();
}

bool undo_studio_operation(ecs::World& world) {
  SkeletonHistory& history = world.singleton<SkeletonHistory>();
  return step(world.singleton<Skeleton>(), history.undo, history.redo);
}

bool redo_studio_operation(ecs::World& world) {
  SkeletonHistory& history = world.singleton<SkeletonHistory>();
  return step(world.singleton<Skeleton>(), history.redo, history.undo);
}

}  // namespace sks::systems
