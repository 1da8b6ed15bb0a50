#pragma once
// Where the site stands and what time it is there, a singleton: once a time is set (by the
// scene's site or the presenter's T key) the sun stands where it does at that time, so shadow
// studies run inside a presentation and replay like everything else.

#include <cstdint>
#include <tuple>

#include "components/component_ids.hpp"

namespace sks {

struct SiteClock {
  static constexpr std::uint16_t component_id = component_ids::site_clock;
  static constexpr const char* component_name = "SiteClock";

  bool located = false;            // the scene says where it is
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double utc_offset_hours = 0.0;
  double north_deg = 0.0;
  bool set = false;                // a time is set; otherwise the file's sun stands
  std::int32_t year = 2026;        // the time on the site's clock
  std::int32_t month = 6;
  std::int32_t day = 21;
  std::int32_t hour = 12;
  std::int32_t minute = 0;
  float daylight_intensity = 3.0f; // the sun's strength while it is up (the file's)

  static constexpr auto fields() {
    return std::make_tuple(&SiteClock::located, &SiteClock::latitude_deg, &SiteClock::longitude_deg, &SiteClock::utc_offset_hours,
                           &SiteClock::north_deg, &SiteClock::set, &SiteClock::year, &SiteClock::month, &SiteClock::day,
                           &SiteClock::hour, &SiteClock::minute, &SiteClock::daylight_intensity);
  }
};

}  // namespace sks
