#pragma once
// What a HID report descriptor says about the reports a device sends and accepts: per report ID and
// direction, the fields with their bit place, usages, ranges and units. Plain data; built by
// parse_descriptor (descriptor.hpp) and read by the field extraction and the pen decoder.

#include <cstdint>
#include <string>
#include <vector>

namespace sks::hid {

enum class ReportKind : std::uint8_t { input, output, feature };

// The data bits of an Input/Output/Feature item (HID 1.11 §6.2.2.5).
namespace field_flag {
inline constexpr std::uint32_t constant = 1u << 0;
inline constexpr std::uint32_t variable = 1u << 1;  // clear: an array of usage selectors
inline constexpr std::uint32_t relative = 1u << 2;
inline constexpr std::uint32_t wrap = 1u << 3;
inline constexpr std::uint32_t nonlinear = 1u << 4;
inline constexpr std::uint32_t no_preferred = 1u << 5;
inline constexpr std::uint32_t null_state = 1u << 6;
inline constexpr std::uint32_t buffered_bytes = 1u << 8;
}  // namespace field_flag

// Collection types as the Collection item encodes them.
namespace collection_type {
inline constexpr std::uint8_t physical = 0;
inline constexpr std::uint8_t application = 1;
inline constexpr std::uint8_t logical = 2;
}  // namespace collection_type

struct Collection {
  std::uint8_t type = 0;
  std::uint32_t usage = 0;  // page << 16 | id
  int parent = -1;          // index into ReportLayout::collections, -1 at the top
};

struct Field {
  std::uint32_t bit_offset = 0;  // from the first bit after the report ID byte (if the device uses IDs)
  std::uint32_t bit_size = 0;    // of one element
  std::uint32_t count = 0;       // elements
  std::uint32_t flags = 0;       // field_flag bits
  // Variable field: element i has usages[min(i, size-1)] (the last usage repeats, as in the kernel).
  // Array field: element values select usages[value - logical_min]. Padding (no usage) is not kept:
  // it only moves the offsets of the fields after it.
  std::vector<std::uint32_t> usages;
  std::int64_t logical_min = 0;
  std::int64_t logical_max = 0;
  std::int64_t physical_min = 0;  // equal to the logical range when the descriptor gives none
  std::int64_t physical_max = 0;
  std::uint32_t unit = 0;
  std::int32_t unit_exponent = 0;
  int collection = -1;  // innermost enclosing collection

  bool is_constant() const { return (flags & field_flag::constant) != 0; }
  bool is_variable() const { return (flags & field_flag::variable) != 0; }
  bool is_relative() const { return (flags & field_flag::relative) != 0; }
  bool is_signed() const { return logical_min < 0; }
  bool range_valid() const { return logical_max > logical_min; }
  std::uint32_t usage(std::uint32_t element) const {
    if (usages.empty()) return 0;
    return usages[element < usages.size() ? element : usages.size() - 1];
  }
};

struct Report {
  std::uint8_t id = 0;  // 0 when the device uses no report IDs
  ReportKind kind = ReportKind::input;
  std::uint32_t bit_length = 0;  // without the ID byte
  std::vector<Field> fields;

  // Bytes on the wire, the ID byte included when the device uses IDs.
  std::uint32_t byte_length(bool with_id) const { return (bit_length + 7) / 8 + (with_id ? 1u : 0u); }
};

struct ReportLayout {
  bool uses_report_ids = false;
  std::vector<Report> reports;  // in the order the descriptor first mentions them
  std::vector<Collection> collections;
  std::vector<std::string> warnings;  // tolerated faults ("descriptor byte N: ..."), as the kernel tolerates them

  const Report* find(ReportKind kind, std::uint8_t id) const {
    for (const Report& r : reports)
      if (r.kind == kind && r.id == id) return &r;
    return nullptr;
  }
  // The usage of the outermost application collection around `collection`, 0 if none.
  std::uint32_t application_of(int collection) const {
    std::uint32_t usage = 0;
    for (int c = collection; c >= 0 && c < static_cast<int>(collections.size()); c = collections[c].parent)
      if (collections[c].type == collection_type::application) usage = collections[c].usage;
    return usage;
  }
};

}  // namespace sks::hid
