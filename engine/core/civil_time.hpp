#pragma once
// A date and time on a site's clock, as a presenter gives it ("2026-06-21T15:00"), and the
// Julian day it names. The clock is the site's standard time, a fixed offset from UTC in hours;
// daylight saving is the presenter's to add (give the offset in force that day).

#include <cstdint>
#include <string>

namespace sks {

struct CivilTime {
  int year = 2000;
  int month = 1;  // 1 to 12
  int day = 1;    // 1 to the month's length
  int hour = 12;
  int minute = 0;
  int second = 0;
  bool utc = false;  // written with a trailing Z: the offset is ignored
};

// "YYYY-MM-DDTHH:MM", "YYYY-MM-DDTHH:MM:SS", either with a trailing "Z" for UTC; a space may
// stand for the T. Years 1901 to 2099 (the solar position's range). Throws std::invalid_argument
// that says what is wrong.
CivilTime parse_civil_time(const std::string& text);

// "2026-06-21T15:00" (seconds only where they are not 0; "Z" for UTC).
std::string civil_time_text(const CivilTime& time);

// The Julian day (UT) of `time` on a clock `utc_offset_hours` ahead of UTC.
double julian_day(const CivilTime& time, double utc_offset_hours);

// `time` moved on by `minutes` (negative: back), across days, months and years.
CivilTime add_minutes(const CivilTime& time, int minutes);

}  // namespace sks
