#pragma once
// Face of systems/history (tests/house_rules_test.cpp lists it): other capabilities may include it.
// Operations on the EditHistory component, shared by the systems that make edits and the one
// that undoes them. They act on components only.

#include <cstddef>

#include "components/edit_history.hpp"
#include "components/stroke.hpp"
#include "engine/ecs/world.hpp"

namespace sks::systems {

// Undo reaches this many edits back (Krita keeps 30, Photoshop 50; a pen session's edits are small).
inline constexpr std::size_t max_undo_edits = 1000;

// Records a finished edit. Edits that were undone can no longer be redone: strokes they added
// are destroyed, since nothing can bring them back. Past max_undo_edits the oldest edit goes, and
// the strokes it erased with it: an hour of drawing and erasing keeps a World of bounded size.
void push_edit(ecs::World& world, EditAction action);

// Step back or forward through the history; false when there is nothing to undo or redo.
bool undo_edit(ecs::World& world);
bool redo_edit(ecs::World& world);

}  // namespace sks::systems
