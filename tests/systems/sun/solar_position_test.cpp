#include "systems/sun/solar_position.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "engine/core/civil_time.hpp"

namespace sks::sun {
namespace {

SolarPosition at(const char* when, double utc_offset, double latitude, double longitude) {
  return solar_position(julian_day(parse_civil_time(when), utc_offset), {latitude, longitude});
}

// NREL's Solar Position Algorithm report (Reda and Andreas 2004, table A5.1): Golden, Colorado,
// 17 October 2003, 12:30:30 local standard time (UTC-7): topocentric zenith 50.11162 degrees,
// azimuth 194.34024, equation of time 14.641503 minutes. SPA is good to 0.0003 degrees; its
// refraction is for 820 mbar and 11 C where NOAA's is for sea level, 0.003 degrees apart here.
TEST(SolarPosition, AgreesWithNrelsWorkedExampleToAHundredthOfADegree) {
  const SolarPosition p = at("2003-10-17T12:30:30", -7.0, 39.742476, -105.1786);
  EXPECT_NEAR(90.0 - p.elevation_deg, 50.11162, 0.01);
  EXPECT_NEAR(p.azimuth_deg, 194.34024, 0.01);
  EXPECT_NEAR(p.equation_of_time_min, 14.641503, 0.02);
  EXPECT_NEAR(p.declination_deg, -9.31434, 0.01);
}

TEST(SolarPosition, AtTheJuneSolsticeTheSunStandsAboveTheTropicOfCancer) {
  // 2026's June solstice is at 08:24 UTC; at that instant the subsolar point is at 23.44 N.
  const SolarPosition p = at("2026-06-21T08:24Z", 0.0, 23.436, 0.0);
  EXPECT_NEAR(p.declination_deg, 23.436, 0.005);
  // And at local solar noon on the tropic the sun is overhead.
  const SolarPosition noon = at("2026-06-21T12:00Z", 0.0, 23.436, -(p.equation_of_time_min + 24.0) / 4.0 + 6.0);
  EXPECT_GT(noon.elevation_deg, 89.5);
}

TEST(SolarPosition, TheEquationOfTimeSwingsAsTheAlmanacSays) {
  EXPECT_NEAR(at("2026-11-03T12:00Z", 0.0, 0.0, 0.0).equation_of_time_min, 16.4, 0.15) << "its early November high";
  EXPECT_NEAR(at("2026-02-11T12:00Z", 0.0, 0.0, 0.0).equation_of_time_min, -14.2, 0.15) << "its mid February low";
}

TEST(SolarPosition, MorningSunIsInTheEastAndItSetsInTheWest) {
  const SolarPosition morning = at("2026-03-20T07:30", 1.0, 48.85, 2.35);  // Paris, equinox
  EXPECT_GT(morning.azimuth_deg, 80.0);
  EXPECT_LT(morning.azimuth_deg, 110.0);
  EXPECT_GT(morning.elevation_deg, 0.0);
  const SolarPosition evening = at("2026-03-20T18:30", 1.0, 48.85, 2.35);
  EXPECT_GT(evening.azimuth_deg, 250.0);
  EXPECT_LT(evening.azimuth_deg, 280.0);
  EXPECT_LT(at("2026-03-20T23:00", 1.0, 48.85, 2.35).elevation_deg, -20.0) << "night";
}

TEST(SolarPosition, SunlightAtNoonInTheNorthTravelsNorthAndDown) {
  const SolarPosition noon = at("2026-06-21T13:50", 2.0, 48.85, 2.35);  // near solar noon in Paris (CEST)
  const glm::dvec3 light = sunlight_direction(noon, 0.0);
  EXPECT_NEAR(glm::length(light), 1.0, 1e-12);
  EXPECT_LT(light.y, -0.9) << "from high up";
  EXPECT_LT(light.z, 0.0) << "towards -z, north by default";
  EXPECT_NEAR(light.x, 0.0, 0.05);
  // With north turned to +x the same sun shines towards +x.
  const glm::dvec3 turned = sunlight_direction(noon, 90.0);
  EXPECT_GT(turned.x, 0.0);
  EXPECT_NEAR(turned.z, 0.0, 0.05);
  EXPECT_DOUBLE_EQ(turned.y, light.y);
}

TEST(SolarPosition, TheSameInstantGivesTheSameBits) {
  const SolarPosition a = at("2026-06-21T15:00", 2.0, 52.52, 13.40), b = at("2026-06-21T15:00", 2.0, 52.52, 13.40);
  EXPECT_EQ(a.azimuth_deg, b.azimuth_deg);
  EXPECT_EQ(a.elevation_deg, b.elevation_deg);
}

}  // namespace
}  // namespace sks::sun
