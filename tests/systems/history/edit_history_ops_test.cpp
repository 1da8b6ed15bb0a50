#include "systems/history/edit_history_ops.hpp"

#include <gtest/gtest.h>

namespace sks::systems {
namespace {

ecs::Entity add_stroke(ecs::World& world, bool hidden = false) {
  const ecs::Entity e = world.create();
  Stroke& s = world.emplace<Stroke>(e);
  s.finished = true;
  s.hidden = hidden;
  s.points.push_back({});
  return e;
}

TEST(EditHistoryOps, UndoReachesMaxUndoEditsBackAndTheStrokesOnlyTheOldestEditErasedGo) {
  ecs::World world;
  const ecs::Entity kept = add_stroke(world);
  push_edit(world, EditAction{EditKind::add_stroke, {kept}});
  const ecs::Entity erased = add_stroke(world, true);  // wiped out by the next edit
  push_edit(world, EditAction{EditKind::erase_strokes, {erased}});
  for (std::size_t i = 2; i < max_undo_edits; ++i) push_edit(world, EditAction{EditKind::add_stroke, {add_stroke(world)}});
  EXPECT_EQ(world.read_singleton<EditHistory>()->actions.size(), max_undo_edits);
  EXPECT_TRUE(world.alive(erased)) << "its erase can still be undone";

  push_edit(world, EditAction{EditKind::add_stroke, {add_stroke(world)}});
  EXPECT_EQ(world.read_singleton<EditHistory>()->actions.size(), max_undo_edits);
  EXPECT_TRUE(world.alive(kept)) << "a stroke whose adding can no longer be undone stays in the drawing";
  push_edit(world, EditAction{EditKind::add_stroke, {add_stroke(world)}});
  EXPECT_FALSE(world.alive(erased)) << "nothing can bring an erased stroke back once its erase is gone";
  EXPECT_EQ(world.read_singleton<EditHistory>()->applied, max_undo_edits);
  for (std::size_t i = 0; i < max_undo_edits; ++i) EXPECT_TRUE(undo_edit(world));
  EXPECT_FALSE(undo_edit(world));
  EXPECT_FALSE(world.read<Stroke>(kept).hidden);
}

}  // namespace
}  // namespace sks::systems
