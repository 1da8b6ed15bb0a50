#pragma once
// One decoded pen report: position and pressure normalised to 0..1, tilt in degrees, the switches,
// and the raw values beside them (for checks against what a vendor tool printed). Plain data.

#include <cstdint>

namespace sks::hid {

struct PenSample {
  std::uint64_t time_us = 0;
  std::uint8_t report_id = 0;
  double x = 0.0;         // 0 left .. 1 right of the tablet's active area, clamped
  double y = 0.0;         // 0 top .. 1 bottom, clamped
  double pressure = 0.0;  // 0..1, clamped
  bool has_tilt = false;
  double tilt_x = 0.0;  // degrees, positive toward the right
  double tilt_y = 0.0;  // degrees, positive toward the bottom
  bool tip = false;     // touching, with either end
  bool barrel = false;
  bool barrel2 = false;
  bool eraser = false;  // the eraser end (Eraser or Invert)
  bool in_range = false;
  bool synthetic = false;  // made by the proximity timeout, not read from the device
  std::int64_t x_raw = 0;
  std::int64_t y_raw = 0;
  std::int64_t pressure_raw = 0;
};

}  // namespace sks::hid
