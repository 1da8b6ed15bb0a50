#include "systems/history/edit_history_ops.hpp"

#include <utility>

#include "systems/history/undo_list.hpp"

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
  // Strokes only a dropped entry could bring back go with it: those an undone add hid, those the
  // oldest erase hid.
  UndoList<EditAction>(history.actions, history.applied).push(std::move(action), max_undo_edits, [&](const EditAction& a, bool was_done) {
    if (a.kind == (was_done ? EditKind::erase_strokes : EditKind::add_stroke))
      for (const ecs::Entity e : a.strokes) world.destroy(e);
  });
}

bool undo_edit(ecs::World& world) {
  EditHistory& history = world.singleton<EditHistory>();
  const EditAction* action = UndoList<EditAction>(history.actions, history.applied).undo();
  if (action != nullptr) show(world, *action, false);
  return action != nullptr;
}

bool redo_edit(ecs::World& world) {
  EditHistory& history = world.singleton<EditHistory>();
  const EditAction* action = UndoList<EditAction>(history.actions, history.applied).redo();
  if (action != nullptr) show(world, *action, true);
  return action != nullptr;
}

}  // namespace sks::systems
