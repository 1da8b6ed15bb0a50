#pragma once
// The walkthrough from the keyboard: Right, Page Down or N goes to the next viewpoint, Left,
// Page Up or P to the previous one, Home to the first (presentation remotes send Page Up and Page
// Down). Each key press starts a camera move (camera_system.hpp).

#include "engine/ecs/world.hpp"

namespace sks::systems {

void walk_viewpoints_by_keys(ecs::World& world);

}  // namespace sks::systems
