#include "engine/core/civil_time.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace sks {
namespace {

TEST(CivilTime, ReadsWhatPresentersWrite) {
  const CivilTime t = parse_civil_time("2026-06-21T15:00");
  EXPECT_EQ(t.year, 2026);
  EXPECT_EQ(t.month, 6);
  EXPECT_EQ(t.day, 21);
  EXPECT_EQ(t.hour, 15);
  EXPECT_EQ(t.minute, 0);
  EXPECT_FALSE(t.utc);
  const CivilTime s = parse_civil_time("2003-10-17 12:30:30Z");
  EXPECT_EQ(s.second, 30);
  EXPECT_TRUE(s.utc);
  EXPECT_EQ(civil_time_text(t), "2026-06-21T15:00");
  EXPECT_EQ(civil_time_text(s), "2003-10-17T12:30:30Z");
}

TEST(CivilTime, RefusesWhatIsNotADateAndSaysWhy) {
  for (const char* bad : {"", "2026-06-21", "2026-6-21T15:00", "2026-02-29T10:00", "2026-13-01T10:00", "2026-06-21T24:00",
                          "2026-06-21T15:00+02", "1850-06-21T15:00", "2026-06-21T15:60"}) {
    EXPECT_THROW(parse_civil_time(bad), std::invalid_argument) << bad;
  }
  try {
    parse_civil_time("2026-02-30T10:00");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "'2026-02-30T10:00' is not a date and time like 2026-06-21T15:00: no day 30 in that month");
  }
  EXPECT_NO_THROW(parse_civil_time("2024-02-29T10:00")) << "a leap day";
}

TEST(CivilTime, JulianDaysCountFromNoonOnTheFirstOf2000) {
  EXPECT_DOUBLE_EQ(julian_day(parse_civil_time("2000-01-01T12:00Z"), 5.0), 2451545.0) << "UTC ignores the offset";
  EXPECT_DOUBLE_EQ(julian_day(parse_civil_time("2000-01-01T14:00"), 2.0), 2451545.0);
  EXPECT_DOUBLE_EQ(julian_day(parse_civil_time("2000-01-01T07:00"), -5.0), 2451545.0) << "New York's clock";
  EXPECT_NEAR(julian_day(parse_civil_time("2003-10-17T12:30:30"), -7.0), 2452930.312847, 1e-6) << "NREL SPA's example";
}

TEST(CivilTime, MinutesCarryAcrossDaysMonthsAndYears) {
  EXPECT_EQ(civil_time_text(add_minutes(parse_civil_time("2026-12-31T23:30"), 45)), "2027-01-01T00:15");
  EXPECT_EQ(civil_time_text(add_minutes(parse_civil_time("2024-03-01T00:10"), -20)), "2024-02-29T23:50");
  EXPECT_EQ(civil_time_text(add_minutes(parse_civil_time("2026-06-21T15:00"), -3 * 1440)), "2026-06-18T15:00");
}

}  // namespace
}  // namespace sks
