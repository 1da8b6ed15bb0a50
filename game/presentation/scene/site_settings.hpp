#pragma once
// Where on Earth a site stands: the `extras.sketchstage.site` object of the glTF scene
// (docs/scene-format.md), so shadow studies put the sun where it is at a date and time.

#include <optional>
#include <string>

#include "engine/core/civil_time.hpp"

namespace sks::game {

struct SiteLocation {
  double latitude_deg = 0.0;      // north positive
  double longitude_deg = 0.0;     // east positive
  double utc_offset_hours = 0.0;  // the site's standard clock; absent: the nominal zone, longitude / 15
  double north_deg = 0.0;         // true north turned from the scene's -z, clockwise seen from above
  std::optional<CivilTime> time;  // a time to study: the sun stands where it is then, not the file's light
};

// Nothing when the scene's extras hold no `sketchstage.site`; faults name the file and pointer.
std::optional<SiteLocation> read_site_location(const std::string& scene_extras_json, const std::string& extras_pointer,
                                               const std::string& file);

}  // namespace sks::game
