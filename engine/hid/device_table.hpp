#pragma once
// The device table: facts about pen tablets whose descriptors lie or that need a nudge, kept as
// data in assets/tablets/devices.txt (built into the program, parsed on first use), never as
// branches in the decoder. docs/hid.md gives the format; each row says where its facts came from.
// A row matches on vendor, product (or any product of the vendor) and the start of the firmware
// string (string descriptor 201 on Huion, 4 or 5 on XP-Pen); the most specific row wins: an exact
// product before any product, then the longest firmware prefix.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/hid/vendor_layout.hpp"

namespace sks::hid {

namespace row_fix {
inline constexpr std::uint32_t swap_xy = 1u << 0;  // applied before the flips
inline constexpr std::uint32_t flip_x = 1u << 1;
inline constexpr std::uint32_t flip_y = 1u << 2;
inline constexpr std::uint32_t flip_tilt_y = 1u << 3;
}  // namespace row_fix

// What the host sends to unlock a tablet's full mode.
enum class ModeSwitch : std::uint8_t { none, feature_report, output_report, string_descriptor };

// The reports a tablet sends once switched, where its descriptor no longer says: UC-Logic v2
// (engine/hid/uclogic.hpp), whose parameters the switching string descriptor returns, or a
// vendor layout of the table.
enum class ModeLayout : std::uint8_t { descriptor, uclogic_v2, vendor };


struct DeviceRow {
  std::uint16_t vendor = 0;
  std::uint16_t product = 0;
  bool any_product = false;
  std::string firmware_prefix;  // empty: any firmware
  // The row is for an interface whose own report descriptor is this many bytes (0: any), as the
  // kernel's drivers tell a tablet's interfaces and firmware apart.
  std::size_t descriptor_length = 0;
  // The descriptor to read instead of the device's own (empty: its own), as hid-uclogic and
  // hid-kye replace a descriptor that misdescribes the pen or has none.
  std::vector<std::uint8_t> descriptor;
  std::uint8_t firmware_string = 0;  // the string descriptor that holds the firmware (0: none needed)
  std::string name;             // the device or family, as its maker names it
  std::string source;           // where the facts came from
  std::string why;              // what goes wrong without the row
  std::uint32_t fixes = 0;      // row_fix bits
  // The real logical maxima when the descriptor's are wrong (0: the descriptor's).
  std::int64_t x_max = 0;
  std::int64_t y_max = 0;
  std::int64_t pressure_max = 0;
  // The active area in mm (0: unknown), where the mode layout has no descriptor to say.
  double width_mm = 0.0;
  double height_mm = 0.0;
  ModeSwitch mode_switch = ModeSwitch::none;
  std::vector<std::uint8_t> mode_bytes;  // the report to send, or {index} of the string to read
  ModeLayout mode_layout = ModeLayout::descriptor;
  std::size_t vendor_layout = 0;  // ModeLayout::vendor: the index in DeviceTable::layouts()
  std::uint32_t proximity_timeout_us = 0;  // 0: the default
  // Firmware that sends a second barrel button through Invert or Eraser, on a pen with no eraser
  // end: the bit is that button (`invert bit: barrel2`, `eraser bit: barrel2`).
  bool invert_is_barrel2 = false;
  bool eraser_is_barrel2 = false;
  std::size_t line = 0;                    // where the row starts in its table, for messages

  bool matches(std::uint16_t v, std::uint16_t p, std::string_view firmware, std::size_t own_descriptor_length = 0) const {
    return vendor == v && (any_product || product == p) && firmware.starts_with(firmware_prefix) &&
           (descriptor_length == 0 || descriptor_length == own_descriptor_length);
  }
  // "28bd:0075" or "256c:*", with " firmware HUION_*" or " descriptor of 234 bytes" where it needs one.
  std::string match_text() const;
};

class DeviceTable {
 public:
  // `text` in the format of assets/tablets/devices.txt; throws HidError "NAME:LINE: what" on the
  // first fault (an unknown key, a bad value, a row missing its name, source or why, two rows
  // that match the same devices).
  static DeviceTable parse(std::string_view text, const std::string& name);

  std::span<const DeviceRow> rows() const { return rows_; }
  std::span<const VendorLayout> layouts() const { return layouts_; }
  // The most specific row that matches, or nullptr: an exact product before any, a row for the
  // descriptor's length before one for any, then the longest firmware prefix.
  const DeviceRow* find(std::uint16_t vendor, std::uint16_t product, std::string_view firmware, std::size_t descriptor_length = 0) const;
  // The string descriptors that hold the firmware strings this device's rows look for, in order.
  std::vector<std::uint8_t> firmware_strings(std::uint16_t vendor, std::uint16_t product) const;

 private:
  std::vector<DeviceRow> rows_;
  std::vector<VendorLayout> layouts_;
};

// assets/tablets/devices.txt as this program was built with it.
const DeviceTable& shipped_device_table();
std::string_view shipped_device_table_text();

}  // namespace sks::hid
