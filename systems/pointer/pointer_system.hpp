#pragma once
// Pen and pointer state: keeps PointerState and KeyboardState current from the tick's events.

#include "engine/ecs/world.hpp"

namespace sks::systems {

// Pressure a mouse drag draws with: mice have no pressure sensor.
inline constexpr float mouse_pressure = 0.5f;

void update_pointer(ecs::World& world);

}  // namespace sks::systems
