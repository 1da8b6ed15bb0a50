#include "engine/hid/vendor_layout.hpp"

#include <charconv>
#include <vector>

#include "engine/core/quoted_text.hpp"
#include "engine/hid/table_text.hpp"

namespace sks::hid {

namespace {

constexpr std::uint32_t max_report_bytes = 64;

using table_text::parts;
using table_text::words;

bool whole(std::string_view text, std::uint32_t& out, int base = 10) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out, base);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

bool hex_byte(std::string_view text, std::uint8_t& out) {
  const std::optional<std::uint8_t> byte = table_text::hex_byte(text);
  if (byte) out = *byte;
  return byte.has_value();
}

// BYTE:BITS, the piece's first bit being bit 0 of that byte.
bool piece(std::string_view text, std::uint32_t& bit_offset, std::uint32_t& bit_size) {
  const std::size_t colon = text.find(':');
  std::uint32_t byte = 0;
  if (colon == std::string_view::npos || !whole(text.substr(0, colon), byte) || !whole(text.substr(colon + 1), bit_size)) return false;
  bit_offset = byte * 8;
  return byte < max_report_bytes && bit_size >= 1 && bit_size <= 32 && bit_offset + bit_size <= max_report_bytes * 8;
}

// BYTE:BITS [BYTE:BITS] [signed] [negated]: a value, its high bits in the second piece.
std::string value(std::string_view text, PenValue& v) {
  const std::string form = "is BYTE:BITS, a second BYTE:BITS for its high bits, then signed or negated if so, such as 2:16 10:8; not " +
                           quote_word(text);
  v = PenValue{};
  int pieces = 0;
  for (const std::string_view w : words(text)) {
    if (w == "signed") v.is_signed = true;
    else if (w == "negated") v.negated = true;
    else if (pieces == 0 && piece(w, v.bit_offset, v.bit_size)) ++pieces;
    else if (pieces == 1 && piece(w, v.high_bit_offset, v.high_bit_size)) ++pieces;
    else return form;
  }
  if (pieces == 0) return form;
  if (v.bit_size + v.high_bit_size > 32) return "takes at most 32 bits in all; not " + quote_word(text);
  if (v.is_signed && v.high_bit_size > 0) return "cannot be signed and split: " + quote_word(text);
  return {};
}

// BYTE.BIT: a switch.
std::string bit(std::string_view text, PenValue& v) {
  const std::size_t dot = text.find('.');
  std::uint32_t byte = 0, b = 0;
  if (dot == std::string_view::npos || !whole(text.substr(0, dot), byte) || !whole(text.substr(dot + 1), b) || byte >= max_report_bytes || b > 7)
    return "is BYTE.BIT, such as 1.0; not " + quote_word(text);
  v = PenValue{};
  v.bit_offset = byte * 8 + b;
  v.bit_size = 1;
  return {};
}

// `byte N = XX` or `byte N & MM = XX`, several apart by commas.
std::string tests(std::string_view text, std::vector<ByteTest>& out) {
  out.clear();
  for (const std::string_view t : parts(text, ',')) {
    const std::vector<std::string_view> w = words(t);
    ByteTest test;
    const bool masked = w.size() == 6 && w[2] == "&" && hex_byte(w[3], test.mask);
    const bool plain = w.size() == 4;
    if ((!masked && !plain) || w[0] != "byte" || !whole(w[1], test.byte) || test.byte >= max_report_bytes || w[w.size() - 2] != "=" ||
        !hex_byte(w.back(), test.value))
      return "takes tests such as 'byte 1 = c0' or 'byte 1 & 40 = 40', apart by commas; not " + quote_word(t);
    if ((test.value & test.mask) != test.value) return "tests " + quote_word(t) + ", which no byte passes";
    out.push_back(test);
  }
  if (out.empty()) return "has no test";
  return {};
}

std::uint32_t end_byte(const PenValue& v) {
  return v.present() ? (v.bit_offset + v.bit_size + 7) / 8 : 0;
}

}  // namespace

std::string set_vendor_layout_key(VendorLayout& layout, std::string_view key, std::string_view text) {
  PenReport& pen = layout.pen;
  if (key == "source") {
    layout.source = text;
    return {};
  }
  if (key == "report id") {
    if (text == "none") {
      layout.has_report_id = false;
      return {};
    }
    if (!hex_byte(text, pen.report_id)) return "is a hex byte such as 08, or none; not " + quote_word(text);
    layout.has_report_id = true;
    return {};
  }
  if (key == "length") {
    if (!whole(text, pen.byte_length) || pen.byte_length < 2 || pen.byte_length > max_report_bytes)
      return "is the report's bytes, its ID included, from 2 to " + std::to_string(max_report_bytes) + "; not " + quote_word(text);
    return {};
  }
  if (key == "pen when") return tests(text, pen.pen_when);
  if (key == "not pen when") return tests(text, pen.not_pen_when);
  if (key == "out of range when") return tests(text, pen.out_of_range_when);
  if (key == "x") return value(text, pen.x);
  if (key == "y") return value(text, pen.y);
  if (key == "pressure") return value(text, pen.pressure);
  if (key == "tilt x") return value(text, pen.tilt_x);
  if (key == "tilt y") return value(text, pen.tilt_y);
  if (key == "tip") return bit(text, pen.tip);
  if (key == "barrel") return bit(text, pen.barrel);
  if (key == "barrel2") return bit(text, pen.barrel2);
  if (key == "eraser") return bit(text, pen.eraser);
  if (key == "invert") return bit(text, pen.invert);
  if (key == "in range") return bit(text, pen.in_range);
  return "is not a layout key (" + std::string(vendor_layout_keys) + ")";
}

std::string vendor_layout_fault(const VendorLayout& layout) {
  const PenReport& pen = layout.pen;
  if (layout.source.empty()) return "has no source (where its facts came from)";
  if (pen.byte_length == 0) return "has no length";
  if (!pen.x.present() || !pen.y.present()) return "has no x or no y";
  // Position, pressure and switches lie in every report; tilt and a high piece past a short
  // report read as 0 (XP-Pen's shorter reports end before them).
  for (const PenValue* v : {&pen.x, &pen.y, &pen.pressure, &pen.tip, &pen.barrel, &pen.barrel2, &pen.eraser, &pen.invert, &pen.in_range})
    if (end_byte(*v) > pen.byte_length) return "reads past its length of " + std::to_string(pen.byte_length) + " bytes";
  for (const auto* list : {&pen.pen_when, &pen.not_pen_when, &pen.out_of_range_when})
    for (const ByteTest& t : *list)
      if (t.byte >= pen.byte_length) return "tests byte " + std::to_string(t.byte) + ", past its length of " + std::to_string(pen.byte_length) + " bytes";
  return {};
}

PenReport vendor_pen_report(const VendorLayout& layout, std::int64_t x_max, std::int64_t y_max, std::int64_t pressure_max) {
  PenReport pen = layout.pen;
  pen.x.logical_max = x_max;
  pen.y.logical_max = y_max;
  pen.pressure.logical_max = pressure_max;
  for (PenValue* tilt : {&pen.tilt_x, &pen.tilt_y}) {
    if (!tilt->present()) continue;
    // Vendor tilt is whole degrees.
    tilt->logical_min = tilt->is_signed ? -(std::int64_t{1} << (tilt->bit_size - 1)) : 0;
    tilt->logical_max = tilt->is_signed ? (std::int64_t{1} << (tilt->bit_size - 1)) - 1 : (std::int64_t{1} << tilt->bit_size) - 1;
    tilt->degrees_per_unit = 1.0;
  }
  for (PenValue* b : {&pen.tip, &pen.barrel, &pen.barrel2, &pen.eraser, &pen.invert, &pen.in_range}) b->logical_max = 1;
  return pen;
}

}  // namespace sks::hid
