#pragma once
// Face of systems/history (tests/house_rules_test.cpp lists it): other capabilities may include it.
// Operations on the SkeletonHistory component, shared by the systems that make studio operations
// (structuring, posturing) and the one that undoes them. They act on components only.

#include <cstddef>

#include "components/skeleton.hpp"
#include "engine/ecs/world.hpp"

namespace sks::systems {

// Undo reaches this many operations back, as the drawing's edits do: an hour in the studio keeps a
// history of bounded size.
inline constexpr std::size_t max_undo_operations = 1000;

// Records `before` as the state an operation started from; forgets what could be redone.
void record_studio_operation(ecs::World& world, const Skeleton& before);

// Step back or forward through whole operations; false when there is nothing to undo or redo.
bool undo_studio_operation(ecs::World& world);
bool redo_studio_operation(ecs::World& world);

}  // namespace sks::systems
