#pragma once
// The footprint of the presentation's design mode (components/ground_design.hpp, issue 20): the
// first touch on the ground places the studio's oval there, 24 m by 16 m; from then on the studio's
// own systems shape it (structuring from inside, posturing from the contour, carving from outside,
// their undo). When the keys end the design, this raises the contour into a building (walls and a
// flat roof, systems/building/raised_mesh.hpp) at the site's typical height and importance (or
// revolves it, a side profile, into a round tower), selects it, and clears the studio's
// components; or only clears them when the design is dropped.

#include "engine/ecs/world.hpp"

namespace sks::systems {

inline constexpr double new_footprint_length = 24.0;  // metres, along x
inline constexpr double new_footprint_width = 16.0;   // metres, along z
inline constexpr double default_building_height = 30.0;  // metres, on a site with no buildings

void design_footprint(ecs::World& world);

}  // namespace sks::systems
