#pragma once
// The presentation's time of day: T moves the site's clock an hour on, Shift+T an hour back (the
// first press starts at noon on midsummer day), and the sun follows: where NOAA's equations put
// it, dark while it is below the horizon. A scene that does not say where it stands says so.

#include <string>

#include "engine/ecs/world.hpp"

namespace sks::systems {

// Puts the Sun singleton where the SiteClock's time puts it (nothing when no time is set), and
// returns what the HUD says about it: "sun 2026-06-21T15:00: azimuth 230, elevation 52".
std::string place_sun_by_clock(ecs::World& world);

void move_sun_by_keys(ecs::World& world);

}  // namespace sks::systems
