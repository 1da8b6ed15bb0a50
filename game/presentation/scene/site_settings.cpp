#include "game/presentation/scene/site_settings.hpp"

#include <cmath>
#include <stdexcept>

#include "game/presentation/scene/extras_reader.hpp"

namespace sks::game {

std::optional<SiteLocation> read_site_location(const std::string& scene_extras_json, const std::string& extras_pointer,
                                               const std::string& file) {
  const nlohmann::ordered_json extras = parse_extras(scene_extras_json);
  if (!extras.is_object()) return std::nullopt;
  const ExtrasReader r(file);
  const nlohmann::ordered_json* ours = r.optional_object(extras, extras_pointer, "sketchstage");
  if (ours == nullptr) return std::nullopt;
  const std::string at = extras_pointer + "/sketchstage";
  const nlohmann::ordered_json* site = r.optional_object(*ours, at, "site");
  if (site == nullptr) return std::nullopt;
  const std::string sp = at + "/site";
  for (const char* required : {"latitude", "longitude"})
    if (!site->contains(required)) r.fail(sp + "/" + required, "missing");
  SiteLocation out;
  out.latitude_deg = r.optional_number_in(*site, sp, "latitude", -90.0, 90.0, 0.0);
  out.longitude_deg = r.optional_number_in(*site, sp, "longitude", -180.0, 180.0, 0.0);
  out.utc_offset_hours = r.optional_number_in(*site, sp, "utc_offset_hours", -12.0, 14.0, std::round(out.longitude_deg / 15.0));
  out.north_deg = r.optional_number_in(*site, sp, "north_deg", -360.0, 360.0, 0.0);
  if (const auto time = site->find("time"); time != site->end()) {
    if (!time->is_string()) r.fail(sp + "/time", "expected a date and time like \"2026-06-21T15:00\"");
    try {
      out.time = parse_civil_time(time->get<std::string>());
    } catch (const std::invalid_argument& e) {
      r.fail(sp + "/time", e.what());
    }
  }
  return out;
}

}  // namespace sks::game
