#pragma once
// Keeps the studio's Tool on the pointer: while a structuring or carving stroke goes on, the
// branch's tip and its weight; while a posturing drag goes on, the pen; otherwise the operator a stroke would start where the pointer is, the weight a
// branch (or cut) would start with, and for posturing the contour point the pen is drawn to. Runs after
// structuring, so it shows the tick's result.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void update_tool(ecs::World& world);

}  // namespace sks::systems
