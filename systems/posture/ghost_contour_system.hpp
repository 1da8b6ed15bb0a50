#pragma once
// The ghost of a posturing drag: the contour of the posed skeleton, followed tick by tick from
// the document's contour, re-evaluating only what moved (ghost_tracking.hpp). Cleared when the
// drag ends.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void update_ghost_contour(ecs::World& world);

}  // namespace sks::systems
