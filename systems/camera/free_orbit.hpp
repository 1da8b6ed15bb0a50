#pragma once
// The presenter's free orbit: dragging with the right mouse button turns the camera around the
// site's centre (left and right about the vertical, up and down between 5 and 85 degrees of
// elevation, 0.3 degrees a pixel), and the scroll wheel moves it nearer or further (10 % a step).
// The camera keeps looking the same way relative to the centre; the next viewpoint move starts
// from wherever the orbit left it.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void orbit_camera(ecs::World& world);

}  // namespace sks::systems
