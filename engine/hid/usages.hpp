#pragma once
// The HID usages a pen decoder looks for (HID Usage Tables 1.4: Generic Desktop 0x01, Button 0x09,
// Digitizer 0x0D), as page << 16 | id, and Wacom's vendor page mapped onto them.

#include <cstdint>

namespace sks::hid::usage {

inline constexpr std::uint32_t gd_pointer = 0x010001;
inline constexpr std::uint32_t gd_mouse = 0x010002;
inline constexpr std::uint32_t gd_x = 0x010030;
inline constexpr std::uint32_t gd_y = 0x010031;
inline constexpr std::uint32_t button_1 = 0x090001;
inline constexpr std::uint32_t button_2 = 0x090002;
inline constexpr std::uint32_t button_3 = 0x090003;
inline constexpr std::uint32_t dg_digitizer = 0x0d0001;
inline constexpr std::uint32_t dg_pen = 0x0d0002;
inline constexpr std::uint32_t dg_touch_screen = 0x0d0004;
inline constexpr std::uint32_t dg_touch_pad = 0x0d0005;
inline constexpr std::uint32_t dg_stylus = 0x0d0020;
inline constexpr std::uint32_t dg_puck = 0x0d0021;
inline constexpr std::uint32_t dg_finger = 0x0d0022;
inline constexpr std::uint32_t dg_tip_pressure = 0x0d0030;
inline constexpr std::uint32_t dg_in_range = 0x0d0032;
inline constexpr std::uint32_t dg_invert = 0x0d003c;
inline constexpr std::uint32_t dg_x_tilt = 0x0d003d;
inline constexpr std::uint32_t dg_y_tilt = 0x0d003e;
inline constexpr std::uint32_t dg_tip_switch = 0x0d0042;
inline constexpr std::uint32_t dg_barrel_switch = 0x0d0044;
inline constexpr std::uint32_t dg_eraser = 0x0d0045;
inline constexpr std::uint32_t dg_tablet_pick = 0x0d0046;
inline constexpr std::uint32_t dg_secondary_barrel_switch = 0x0d005a;

inline constexpr std::uint32_t wacom_page = 0xff0d;

// Wacom's generic HID devices put the whole pen on page 0xFF0D: 0xFF0D00xx means Digitizer 0x0D00xx
// and 0xFF0D01xx means Generic Desktop 0x0001xx (so 0x130/0x131 are X/Y), as the wacom driver's
// wacom_equivalent_usage() reads them. A few ids are Wacom's own and stay vendor: sense 0x36,
// serial-high 0x5c, tool type 0x77, distance 0x132.
constexpr std::uint32_t equivalent(std::uint32_t u) {
  if ((u >> 16) != wacom_page) return u;
  const std::uint32_t id = u & 0xffffu;
  if (id == 0x36 || id == 0x5c || id == 0x77 || id == 0x132) return u;
  if ((id & 0xff00u) == 0x0100u) return 0x010000u | (id & 0xffu);
  if ((id & 0xff00u) == 0) return 0x0d0000u | id;
  return u;
}

}  // namespace sks::hid::usage
