#pragma once
// Where the sun stands in a site's sky: NOAA's solar position equations (the NOAA Solar
// Calculator's, after Meeus' Astronomical Algorithms), good to about 0.01 degrees between 1901
// and 2099, with NOAA's atmospheric refraction. Only + - * / sqrt and portable sin, cos and
// atan2 (engine/core/portable_math.hpp): a presentation that moves the sun replays the same
// everywhere.

#include <glm/vec3.hpp>

namespace sks::sun {

struct SitePlace {
  double latitude_deg = 0.0;   // north positive, -90 to 90
  double longitude_deg = 0.0;  // east positive, -180 to 180
};

struct SolarPosition {
  double azimuth_deg = 0.0;      // from true north, clockwise (east 90), 0 to 360
  double elevation_deg = 0.0;    // above the horizon, refraction included
  double declination_deg = 0.0;  // the sun's, that day
  double equation_of_time_min = 0.0;  // apparent minus mean solar time
};

SolarPosition solar_position(double julian_day, const SitePlace& place);

// The way sunlight travels in a scene (unit, y up): from the sun at `position` towards the
// ground. North is the scene's -z turned by `north_deg` clockwise seen from above (towards +x),
// east 90 degrees clockwise from it.
glm::dvec3 sunlight_direction(const SolarPosition& position, double north_deg);

}  // namespace sks::sun
