#pragma once
// The presentation's time of day: T moves the site's clock an hour on, Shift+T an hour back (the
// first press starts at noon on midsummer day), and the sun follows: where NOAA's equations put
// it, dark while it is below the horizon. A scene that does not say where it stands says so.

#include <optional>
#include <string>

#include "components/site_clock.hpp"
#include "engine/core/civil_time.hpp"

#include "engine/ecs/world.hpp"
#include "systems/sun/solar_position.hpp"

namespace sks::systems {

// The clock's time, on the site's clock.
CivilTime site_time(const SiteClock& clock);

// Sets the clock to `time`, one on the site's clock or in UTC (then turned to the site's).
void set_site_time(SiteClock& clock, const CivilTime& time);

// Puts the Sun singleton where the SiteClock's time puts it, dark below the horizon; nothing
// when the clock has no place or no time.
std::optional<sun::SolarPosition> place_sun_by_clock(ecs::World& world);

// What the HUD says of it: "sun 2026-06-21T15:00: azimuth 230, elevation 52".
std::string sun_report(const SiteClock& clock, const sun::SolarPosition& position);

void move_sun_by_keys(ecs::World& world);

}  // namespace sks::systems
