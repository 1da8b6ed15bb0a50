#pragma once
// Keeps the Contour singleton on the Skeleton singleton's iso-line: whenever the skeleton's
// revision moves on, the contour is extracted again.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void update_contour(ecs::World& world);

}  // namespace sks::systems
