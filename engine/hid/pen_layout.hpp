#pragma once
// Where a pen's values are in a device's input reports, found from its report layout: the digitizer
// pen collections (page 0x0D, Wacom's 0xFF0D mapped), and the tablets that send the pen as an
// absolute Generic Desktop mouse with Tip Pressure or In Range (most Huion, XP-Pen, UGEE, VEIKK in
// their default mode), where Button 1 is the tip and Buttons 2 and 3 the barrel switches.

#include <bitset>
#include <cstdint>
#include <vector>

#include "engine/hid/report_layout.hpp"

namespace sks::hid {

// One value in a report. Offsets count from the report's first byte, the ID byte included.
struct PenValue {
  std::uint32_t bit_offset = 0;
  std::uint32_t bit_size = 0;  // 0: the report has no such value
  bool is_signed = false;
  std::int64_t logical_min = 0;
  std::int64_t logical_max = 0;
  // Tilt only: degrees = degrees_offset + degrees_per_unit * value.
  double degrees_per_unit = 0.0;
  double degrees_offset = 0.0;
  // X and Y only: the physical extent in mm when the unit is cm or inch, else 0 (the tablet's
  // aspect then comes from the logical range).
  double length_mm = 0.0;
  // A vendor layout's value split in two (XP-Pen and UC-Logic send the high byte of X and Y after
  // the pressure): these bits sit above the first bit_size, read only where the report holds them.
  std::uint32_t high_bit_offset = 0;
  std::uint32_t high_bit_size = 0;
  bool negated = false;  // a vendor layout's axis that the device reports upside down

  bool present() const { return bit_size > 0; }
};

// A test on one byte of a report, by which a vendor layout tells its pen reports from its pad's.
struct ByteTest {
  std::uint32_t byte = 0;
  std::uint8_t mask = 0xff;
  std::uint8_t value = 0;

  bool holds(std::uint8_t b) const { return (b & mask) == value; }
};

struct PenReport {
  std::uint8_t report_id = 0;
  std::uint32_t byte_length = 0;  // the ID byte included; shorter reports are refused
  bool as_mouse = false;          // the pen disguised as an absolute mouse
  PenValue x, y, pressure, tilt_x, tilt_y;
  PenValue tip, barrel, barrel2, eraser, invert, in_range;
  // Vendor layouts only (a descriptor says none of this): a report is the pen's only when every
  // pen_when test holds and no not_pen_when test does; out_of_range_when says the pen left.
  std::vector<ByteTest> pen_when, not_pen_when, out_of_range_when;
};

struct PenLayout {
  bool uses_report_ids = false;
  std::vector<PenReport> reports;  // input reports only, in descriptor order
  std::bitset<256> input_ids;      // every input report ID the descriptor describes, pen or not

  const PenReport* find(std::uint8_t id) const {
    for (const PenReport& r : reports)
      if (r.report_id == id) return &r;
    return nullptr;
  }
};

// Tilt in degrees for a field: by its physical range and unit when the unit is degrees (0x14) or
// radians (0x12), else its logical range spread over -64..64 degrees as libinput does (Wacom's
// physical range).
void set_tilt_scale(const Field& field, PenValue& value);

// A pen report needs X and Y with a usable range and at least one of tip, pressure and in range.
PenLayout find_pens(const ReportLayout& layout);

}  // namespace sks::hid
