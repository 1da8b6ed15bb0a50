#pragma once
// Undo (Ctrl+Z) and redo (Ctrl+Shift+Z or Ctrl+Y) from the tick's key events.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void apply_history_keys(ecs::World& world);

}  // namespace sks::systems
