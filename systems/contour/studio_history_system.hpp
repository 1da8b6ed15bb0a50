#pragma once
// Ctrl+Z undoes the last whole studio operation, Ctrl+Shift+Z (or Ctrl+Y) redoes it. Keys that
// arrive while a stroke is live wait for nothing: they are ignored, as the stroke is not an
// operation yet.

#include "components/skeleton.hpp"
#include "engine/ecs/world.hpp"

namespace sks::systems {

void apply_studio_history(ecs::World& world);

// Records `before` as the state an operation started from; forgets what could be redone.
void record_studio_operation(ecs::World& world, const Skeleton& before);

}  // namespace sks::systems
