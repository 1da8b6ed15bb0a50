#pragma once
// Ctrl+Z undoes the last whole studio operation, Ctrl+Shift+Z (or Ctrl+Y) redoes it. Keys that
// arrive while a stroke is live are ignored: the stroke is not an operation yet.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void apply_studio_history(ecs::World& world);

}  // namespace sks::systems
