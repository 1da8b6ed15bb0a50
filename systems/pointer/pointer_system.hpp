#pragma once
// Pen and pointer state: keeps PointerState and KeyboardState current from the tick's events.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void update_pointer(ecs::World& world);

}  // namespace sks::systems
