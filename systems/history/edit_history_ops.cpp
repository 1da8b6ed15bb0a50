#include "systems/history/edit_history_ops.hpp"

namespace sks::systems {

namespace {

void set_hidden(ecs::World& world, const EditAction& action, bool hidden) {
  for (const ecs::Entity e : action.strokes)
    if (Stroke* stroke = world.find<Stroke>(e)) stroke->hidden = hidden;
}

// What the document looks like with `action` applied (done) or not.
void show(ecs::World& world, const EditAction& action, bool done) {
  const bool adds = action.kind == EditKind::add_stroke;
  set_hidden(world, action, adds ? !done : done);
}

}  // namespace

void push_edit(ecs::World& world, EditAction action) {
  EditHistory& history = world.singleton<EditHistory>();
  for (std::size_t i = history.applied; i < history.actions.size(); ++i)
    if (history.actions[i].kind == EditKind::add_stroke)
      for (const ecs::Entity e : history.actions[i].strokes) world.destroy(e);
  history.actions.resize(history.applied);
  history.actions.push_back(std::move(action));
  if (history.actions.size() > max_undo_edits) {
    const EditAction& oldest = history.actions.front();
    if (oldest.kind == EditKind::erase_strokes)
      for (const ecs::Entity e : oldest.strokes) world.destroy(e);
    history.actions.erase(history.actions.begin());
  }
  history.applied = static_cast<std::uint32_t>(history.actions.size());
}

bool undo_edit(ecs::World& world) {
  EditHistory& history = world.singleton<EditHistory>();
  if (history.applied == 0) return false;
  --history.applied;
  show(world, history.actions[history.applied], false);
  return true;
}

bool redo_edit(ecs::World& world) {
  EditHistory& history = world.singleton<EditHistory>();
  if (history.applied >= history.actions.size()) return false;
  show(world, history.actions[history.applied], true);
  ++history.applied;
  return true;
}

}  // namespace sks::systems
