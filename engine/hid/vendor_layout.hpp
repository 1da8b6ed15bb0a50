#pragma once
// A vendor mode's pen report as the device table lays it out (`[layout NAME]` sections of
// assets/tablets/devices.txt), for tablets whose vendor mode no descriptor describes: where each
// value sits, and the byte tests that tell the pen's reports from the pad's. docs/hid.md gives
// the keys. Each row that uses a layout gives its X, Y and pressure maxima.

#include <cstdint>
#include <string>
#include <string_view>

#include "engine/hid/pen_layout.hpp"

namespace sks::hid {

struct VendorLayout {
  std::string name;
  std::string source;   // where the layout's facts came from
  PenReport pen;        // logical maxima of X, Y and pressure left 0: a row's
  bool has_report_id = false;  // the report's first byte is pen.report_id
  std::size_t line = 0;        // where the section starts, for messages
};

inline constexpr const char* vendor_layout_keys =
    "source, report id, length, pen when, not pen when, out of range when, x, y, pressure, tilt x, tilt y, tip, barrel, "
    "barrel2, eraser, invert, in range";

// One `key: value` line of a section into `layout`: empty, or what is wrong with it.
std::string set_vendor_layout_key(VendorLayout& layout, std::string_view key, std::string_view value);

// What a whole section lacks (X, Y, a length that holds them), or empty.
std::string vendor_layout_fault(const VendorLayout& layout);

// The layout's pen report with a device's maxima.
PenReport vendor_pen_report(const VendorLayout& layout, std::int64_t x_max, std::int64_t y_max, std::int64_t pressure_max);

}  // namespace sks::hid
