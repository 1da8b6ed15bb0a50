#include "engine/core/civil_time.hpp"

#include <cstdio>
#include <stdexcept>

namespace sks {

namespace {

bool leap(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

int days_in_month(int year, int month) {
  static constexpr int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && leap(year) ? 29 : days[month - 1];
}

// Reads exactly `count` digits at `at`; false where one is not a digit.
bool digits(const std::string& text, std::size_t at, int count, int& value) {
  value = 0;
  for (int i = 0; i < count; ++i) {
    if (at + static_cast<std::size_t>(i) >= text.size()) return false;
    const char c = text[at + static_cast<std::size_t>(i)];
    if (c < '0' || c > '9') return false;
    value = value * 10 + (c - '0');
  }
  return true;
}

// Days since 2000-01-01 of a proleptic Gregorian date (Howard Hinnant's days_from_civil).
long days_from_civil(int y, int m, int d) {
  y -= m <= 2 ? 1 : 0;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468 - 10957;
}

CivilTime civil_from_days(long days, CivilTime time) {
  const long z = days + 10957 + 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const long doe = z - era * 146097;
  const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long mp = (5 * doy + 2) / 153;
  time.day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  time.month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  time.year = static_cast<int>(yoe + era * 400 + (time.month <= 2 ? 1 : 0));
  return time;
}

}  // namespace

CivilTime parse_civil_time(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument("'" + text + "' is not a date and time like 2026-06-21T15:00: " + why);
  };
  CivilTime t;
  if (!digits(text, 0, 4, t.year) || text.size() < 16 || text[4] != '-' || !digits(text, 5, 2, t.month) || text[7] != '-' ||
      !digits(text, 8, 2, t.day) || (text[10] != 'T' && text[10] != ' ') || !digits(text, 11, 2, t.hour) || text[13] != ':' ||
      !digits(text, 14, 2, t.minute))
    fail("write YYYY-MM-DDTHH:MM");
  std::size_t at = 16;
  if (at < text.size() && text[at] == ':') {
    if (!digits(text, at + 1, 2, t.second)) fail("seconds take two digits");
    at += 3;
  }
  if (at < text.size() && text[at] == 'Z') {
    t.utc = true;
    ++at;
  }
  if (at != text.size()) fail("unexpected '" + text.substr(at) + "' at its end");
  if (t.year < 1901 || t.year > 2099) fail("years 1901 to 2099 only");
  if (t.month < 1 || t.month > 12) fail("no month " + std::to_string(t.month));
  if (t.day < 1 || t.day > days_in_month(t.year, t.month)) fail("no day " + std::to_string(t.day) + " in that month");
  if (t.hour > 23 || t.minute > 59 || t.second > 59) fail("hours 0 to 23, minutes and seconds 0 to 59");
  return t;
}

std::string civil_time_text(const CivilTime& t) {
  char text[32];
  if (t.second != 0)
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d%s", t.year, t.month, t.day, t.hour, t.minute, t.second, t.utc ? "Z" : "");
  else
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d%s", t.year, t.month, t.day, t.hour, t.minute, t.utc ? "Z" : "");
  return text;
}

double julian_day(const CivilTime& t, double utc_offset_hours) {
  const double offset = t.utc ? 0.0 : utc_offset_hours;
  const double day_fraction = (t.hour + t.minute / 60.0 + t.second / 3600.0 - offset) / 24.0;
  return 2451544.5 + static_cast<double>(days_from_civil(t.year, t.month, t.day)) + day_fraction;
}

CivilTime add_minutes(const CivilTime& t, int minutes) {
  long total = static_cast<long>(t.hour) * 60 + t.minute + minutes;
  long days = days_from_civil(t.year, t.month, t.day);
  days += total >= 0 ? total / 1440 : -((1439 - total) / 1440);
  total -= (total >= 0 ? total / 1440 : -((1439 - total) / 1440)) * 1440;
  CivilTime out = civil_from_days(days, t);
  out.hour = static_cast<int>(total / 60);
  out.minute = static_cast<int>(total % 60);
  return out;
}

}  // namespace sks
