#include "systems/sun/sun_clock_system.hpp"

#include <cmath>
#include <cstdio>

#include "components/presentation_mode.hpp"
#include "components/site_clock.hpp"
#include "components/sun.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/keys.hpp"
#include "engine/core/civil_time.hpp"
#include "systems/sun/solar_position.hpp"

namespace sks::systems {

namespace {

void set_clock_fields(SiteClock& c, const CivilTime& t) {
  c.year = t.year;
  c.month = t.month;
  c.day = t.day;
  c.hour = t.hour;
  c.minute = t.minute;
}

void say(ecs::World& world, std::string text) {
  PresentationMode& mode = world.singleton<PresentationMode>();
  mode.feedback = std::move(text);
  mode.feedback_tick = static_cast<std::uint32_t>(world.tick());
}

// Noon on the longest day: June 21 in the north, December 21 in the south.
void start_at_midsummer_noon(SiteClock& c) {
  c.year = 2026;
  c.month = c.latitude_deg < 0.0 ? 12 : 6;
  c.day = 21;
  c.hour = 12;
  c.minute = 0;
  c.set = true;
}

constexpr int minutes_per_press = 60;

}  // namespace

CivilTime site_time(const SiteClock& c) { return {c.year, c.month, c.day, c.hour, c.minute, 0, false}; }

void set_site_time(SiteClock& clock, const CivilTime& time) {
  CivilTime local = time;
  if (local.utc) {
    local.utc = false;
    local = add_minutes(local, static_cast<int>(std::lround(60.0 * clock.utc_offset_hours)));
  }
  set_clock_fields(clock, local);
  clock.set = true;
}

std::optional<sun::SolarPosition> place_sun_by_clock(ecs::World& world) {
  const SiteClock* clock = world.read_singleton<SiteClock>();
  if (clock == nullptr || !clock->located || !clock->set) return std::nullopt;
  const sun::SolarPosition position =
      sun::solar_position(julian_day(site_time(*clock), clock->utc_offset_hours), {clock->latitude_deg, clock->longitude_deg});
  Sun& s = world.singleton<Sun>();
  s.direction = glm::vec3(sun::sunlight_direction(position, clock->north_deg));
  s.intensity = position.elevation_deg > 0.0 ? clock->daylight_intensity : 0.0f;
  return position;
}

std::string sun_report(const SiteClock& clock, const sun::SolarPosition& position) {
  const std::string when = civil_time_text(site_time(clock));
  char text[96];
  if (position.elevation_deg > 0.0)
    std::snprintf(text, sizeof text, "sun %s: azimuth %.0f, elevation %.0f", when.c_str(), position.azimuth_deg, position.elevation_deg);
  else
    std::snprintf(text, sizeof text, "sun %s: below the horizon", when.c_str());
  return text;
}

void move_sun_by_keys(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr) return;
  for (const input::InputEvent& e : frame->events) {
    if (e.kind != input::EventKind::key_down || e.key != 'T' || (e.mods & input::key_mod::ctrl) != 0) continue;
    const SiteClock* found = world.read_singleton<SiteClock>();
    if (found == nullptr || !found->located) {
      say(world, "the scene does not say where it stands: no sun by the clock (extras.sketchstage.site)");
      continue;
    }
    SiteClock& clock = world.singleton<SiteClock>();
    const bool back = (e.mods & input::key_mod::shift) != 0;
    if (!clock.set) start_at_midsummer_noon(clock);
    else set_clock_fields(clock, add_minutes(site_time(clock), back ? -minutes_per_press : minutes_per_press));
    if (const std::optional<sun::SolarPosition> position = place_sun_by_clock(world)) say(world, sun_report(clock, *position));
  }
}

}  // namespace sks::systems
