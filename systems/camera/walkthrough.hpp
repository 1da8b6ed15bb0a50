#pragma once
// The walkthrough: where the camera goes next. A move asked for by another system (a
// CameraMoveRequest, from the presentation's chevron gestures) starts first, then each key press:
// Right, Page Down or N goes to the next viewpoint, Left, Page Up or P to the previous one, Home to
// the first (presentation remotes send Page Up and Page Down). Each starts a camera move
// (camera_system.hpp) that move_camera runs.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void walk_viewpoints(ecs::World& world);

}  // namespace sks::systems
