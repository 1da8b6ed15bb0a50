#pragma once
// The HID report-descriptor parser: the whole item grammar (HID 1.11 §6.2.2) read the way the Linux
// kernel's hid-core reads it, so that a layout here matches what Linux makes of the same device:
// - Logical/Physical Maximum are unsigned when the matching Minimum is >= 0 (`15 00 25 ff` is 0..255);
// - Unit Exponent is a signed nibble when it fits in 0..15 (`55 0d` is -3), else a signed value (`55 fd`);
// - a Usage Page after usages in the same local block re-pages them from the last one back;
// - a variable field with more elements than usages repeats the last usage;
// - fields with no usage are padding that only moves the bit offset.

#include <cstdint>
#include <span>

#include "engine/hid/report_layout.hpp"

namespace sks::hid {

// Throws HidError "descriptor byte N: ..." for what the kernel refuses too: a truncated item, Pop
// without Push, End Collection without Collection, Report ID 0 or over 255, Report Size over 256
// bits, Report Count over 12288, a report over 16384 bytes, too deep a nesting. What the kernel
// lets pass (unclosed collections, an empty or inverted logical range, unknown tags, long items)
// becomes a warning in the layout.
ReportLayout parse_descriptor(std::span<const std::uint8_t> descriptor);

}  // namespace sks::hid
