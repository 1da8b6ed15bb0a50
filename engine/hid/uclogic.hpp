#pragma once
// Huion / UC-Logic full-resolution ("v2") vendor mode. Reading string descriptor 200 switches the
// tablet to it and returns its parameters; from then on the pen comes in report 8 with 24-bit X/Y,
// 8191 or more pressure levels and tilt, but in a byte order no descriptor can describe: the high
// bytes of X and Y trail the pressure. The host therefore synthesises a descriptor for the order
// the rewrite below produces (as Linux's hid-uclogic does), and the rewrite is recognised again
// from that descriptor, so a capture that stores it decodes the same way.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "engine/hid/pen_layout.hpp"

namespace sks::hid {

struct UclogicV2Params {
  std::uint32_t x_max = 0;  // logical maxima
  std::uint32_t y_max = 0;
  std::uint16_t pressure_max = 0;
  std::uint16_t resolution_lpi = 0;
};

// String descriptor 200 as read from the device (bLength, bDescriptorType 3, then the data);
// nullopt when it is too short, not a string, or gives a zero range or resolution.
std::optional<UclogicV2Params> parse_uclogic_v2_string(std::span<const std::uint8_t> descriptor);

// The report descriptor for report 8 after rewrite_uclogic_v2_report: tip, barrel, second barrel,
// in range, X/Y 24 bits (inches, exponent -3), pressure 16 bits, X/Y tilt -60..60 degrees.
std::vector<std::uint8_t> uclogic_v2_descriptor(const UclogicV2Params& params);

// True when `pens` has report 8 laid out as that descriptor lays it out (whoever wrote it).
bool is_uclogic_v2_layout(const PenLayout& pens);

inline constexpr std::uint32_t uclogic_v2_report_bytes = 12;

// The raw report (ID 8, at least 12 bytes) into `out` in descriptor order: X and Y get their high
// bytes back, In Range is forced on (the protocol has none; a proximity timeout ends it) and Y tilt
// is negated (the tablet reports it upside down). False for anything else, frame sub-reports
// (byte 1 0xe0 and up: pad buttons, rings, dials) included.
bool rewrite_uclogic_v2_report(std::span<const std::uint8_t> raw, std::span<std::uint8_t, uclogic_v2_report_bytes> out);

}  // namespace sks::hid
