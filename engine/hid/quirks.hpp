#pragma once
// The tablet quirk table: facts about devices whose descriptors lie or that need a nudge, kept as
// data (one row per device, docs/hid.md explains each column). A row matches on vendor, product
// (0: any) and the start of the firmware string (string descriptor 201 on Huion, 4 or 5 on XP-Pen;
// empty: any). Add a row here, never a branch in the decoder.

#include <cstdint>
#include <span>
#include <string_view>

namespace sks::hid {

namespace quirk_fix {
inline constexpr std::uint32_t swap_xy = 1u << 0;  // applied before the flips
inline constexpr std::uint32_t flip_x = 1u << 1;
inline constexpr std::uint32_t flip_y = 1u << 2;
inline constexpr std::uint32_t flip_tilt_y = 1u << 3;
}  // namespace quirk_fix

// What the host sends to unlock a tablet's full mode (issue 8's transport sends it).
enum class ModeSwitch : std::uint8_t { none, feature_report, output_report, string_descriptor };

struct Quirk {
  std::uint16_t vendor = 0;
  std::uint16_t product = 0;
  std::string_view firmware_prefix;
  std::string_view why;
  std::uint32_t fixes = 0;
  // The real logical maxima when the descriptor's are wrong (0: the descriptor's).
  std::int64_t x_max = 0;
  std::int64_t y_max = 0;
  std::int64_t pressure_max = 0;
  ModeSwitch mode_switch = ModeSwitch::none;
  std::span<const std::uint8_t> mode_bytes;  // the report to send, or {index} of the string to read
  std::uint32_t proximity_timeout_us = 0;    // 0: the default
};

// All rows, for listing and tests.
std::span<const Quirk> quirk_table();

// The first row that matches, or nullptr.
const Quirk* find_quirk(std::uint16_t vendor, std::uint16_t product, std::string_view firmware);

}  // namespace sks::hid
