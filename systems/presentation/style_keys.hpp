#pragma once
// V moves the presentation on to its next drawing style (shaded, outlined, sketch, and round
// again; components/presentation_style.hpp). Only the count of presses is simulation state.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void cycle_style_by_keys(ecs::World& world);

}  // namespace sks::systems
