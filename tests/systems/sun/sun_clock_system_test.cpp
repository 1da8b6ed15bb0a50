#include "systems/sun/sun_clock_system.hpp"

#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "components/presentation_mode.hpp"
#include "components/site_clock.hpp"
#include "components/sun.hpp"
#include "engine/core/civil_time.hpp"
#include "engine/input/script.hpp"
#include "engine/sim/simulation.hpp"
#include "engine/sim/track_player.hpp"
#include "systems/sun/solar_position.hpp"

namespace sks::systems {
namespace {

Simulation sun_systems(bool located) {
  Simulation sim({{"sun", move_sun_by_keys}}, 0);
  sim.world().singleton<Sun>();
  sim.world().singleton<PresentationMode>();
  SiteClock& clock = sim.world().singleton<SiteClock>();
  clock.located = located;
  clock.latitude_deg = 48.85;  // Paris, on summer time
  clock.longitude_deg = 2.35;
  clock.utc_offset_hours = 2.0;
  return sim;
}

// Presses `key` (with `mods`, as a script writes them) `times` times, a tick apart, from the
// simulation's next tick on.
void press(Simulation& sim, int times, const std::string& key = "T") {
  std::string script;
  for (int i = 0; i < times; ++i) script += "at " + std::to_string(sim.next_tick() + static_cast<std::uint32_t>(i)) + " key " + key + "\n";
  const input::InputTrack track = input::parse_script(script, "sun keys");
  TrackPlayer player(sim, track);
  while (!player.finished()) player.step();
}

glm::vec3 expected_light(const char* when) {
  const sun::SolarPosition p = sun::solar_position(julian_day(parse_civil_time(when), 2.0), {48.85, 2.35});
  return glm::vec3(sun::sunlight_direction(p, 0.0));
}

TEST(SunClock, TStartsAtMidsummerNoonAndMovesTheSunAnHourAPress) {
  Simulation sim = sun_systems(true);
  press(sim, 1);
  const SiteClock& clock = *sim.world().read_singleton<SiteClock>();
  EXPECT_TRUE(clock.set);
  EXPECT_EQ(clock.month, 6);
  EXPECT_EQ(clock.hour, 12);
  EXPECT_EQ(sim.world().read_singleton<Sun>()->direction, expected_light("2026-06-21T12:00"));
  press(sim, 3);
  EXPECT_EQ(sim.world().read_singleton<SiteClock>()->hour, 15);
  EXPECT_EQ(sim.world().read_singleton<Sun>()->direction, expected_light("2026-06-21T15:00"));
  EXPECT_EQ(sim.world().read_singleton<PresentationMode>()->feedback.rfind("sun 2026-06-21T15:00: azimuth ", 0), 0u)
      << sim.world().read_singleton<PresentationMode>()->feedback;
  press(sim, 1, "T shift");
  EXPECT_EQ(sim.world().read_singleton<SiteClock>()->hour, 14) << "Shift+T: an hour back";
}

TEST(SunClock, AtNightTheSunGivesNoLightAndTheHudSaysSo) {
  Simulation sim = sun_systems(true);
  sim.world().singleton<SiteClock>().daylight_intensity = 3.0f;
  press(sim, 12);  // noon, then 11 hours on: 23:00
  EXPECT_EQ(sim.world().read_singleton<SiteClock>()->hour, 23);
  EXPECT_EQ(sim.world().read_singleton<Sun>()->intensity, 0.0f);
  EXPECT_EQ(sim.world().read_singleton<PresentationMode>()->feedback, "sun 2026-06-21T23:00: below the horizon");
  press(sim, 7);  // 06:00 the next day
  EXPECT_EQ(sim.world().read_singleton<SiteClock>()->day, 22);
  EXPECT_EQ(sim.world().read_singleton<Sun>()->intensity, 3.0f) << "up again";
}

TEST(SunClock, ASceneThatDoesNotSayWhereItIsKeepsItsSunAndSaysWhy) {
  Simulation sim = sun_systems(false);
  const Sun before = *sim.world().read_singleton<Sun>();
  press(sim, 1);
  EXPECT_EQ(sim.world().read_singleton<Sun>()->direction, before.direction);
  EXPECT_FALSE(sim.world().read_singleton<SiteClock>()->set);
  EXPECT_NE(sim.world().read_singleton<PresentationMode>()->feedback.find("extras.sketchstage.site"), std::string::npos);
}

TEST(SunClock, ControlTIsNotTheClocks) {
  Simulation sim = sun_systems(true);
  press(sim, 1, "T ctrl");
  EXPECT_FALSE(sim.world().read_singleton<SiteClock>()->set);
}

}  // namespace
}  // namespace sks::systems
