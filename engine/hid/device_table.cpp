#include "engine/hid/device_table.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "engine/core/quoted_text.hpp"
#include "engine/hid/descriptor.hpp"
#include "engine/hid/hid_error.hpp"
#include "engine/hid/table_text.hpp"

namespace sks::hid {

namespace {

constexpr std::size_t max_mode_bytes = 64;
constexpr std::int64_t max_descriptor_bytes = 4096;  // the kernel's HID_MAX_DESCRIPTOR_SIZE
constexpr std::int64_t max_logical = (std::int64_t{1} << 31) - 1;
constexpr const char* known_keys =
    "name, source, why, firmware, firmware string, descriptor length, descriptor, fixes, x max, y max, pressure max, size mm, "
    "mode switch, mode layout, proximity timeout ms, invert bit, eraser bit";

using table_text::trimmed;
using table_text::words;

class TableReader {
 public:
  explicit TableReader(const std::string& name) : name_(name) {}

  [[noreturn]] void fail(const std::string& what) const { throw HidError(name_ + ":" + std::to_string(line_) + ": " + what); }
  // A fault of the row as a whole, named at its first line.
  [[noreturn]] void fail_row(const std::string& what) const {
    throw HidError(name_ + ":" + std::to_string(row_.line) + ": the row " + row_.match_text() + " " + what);
  }

  void read(std::string_view text, std::vector<DeviceRow>& rows, std::vector<VendorLayout>& layouts) {
    while (!text.empty()) {
      ++line_;
      const std::size_t end = std::min(text.find('\n'), text.size());
      const std::string_view line = text.substr(0, end);
      text.remove_prefix(std::min(end + 1, text.size()));
      for (const char c : line)
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') fail("a control byte in " + quote_word(line));
      const std::string_view content = trimmed(line);
      if (content.empty() || content.front() == '#') continue;
      if (content.front() == '[') {
        finish(rows, layouts);
        begin(content);
      } else {
        entry(content);
      }
    }
    finish(rows, layouts);
    resolve_layouts(rows, layouts);
  }

 private:
  void begin(std::string_view header) {
    if (header.back() != ']')
      fail("a row starts with [VENDOR:PRODUCT], such as [28bd:0075] or [256c:*], a layout with [layout NAME]; not " + quote_word(header));
    const std::string_view inside = header.substr(1, header.size() - 2);
    seen_.clear();
    if (inside.starts_with("layout ")) {
      layout_ = VendorLayout{};
      layout_.name = trimmed(inside.substr(7));
      layout_.line = line_;
      if (layout_.name.empty()) fail("a layout needs a name: [layout NAME]");
      open_ = section::layout;
      return;
    }
    const std::size_t colon = inside.find(':');
    if (colon == std::string_view::npos) fail("expected [VENDOR:PRODUCT], not " + quote_word(header));
    row_ = DeviceRow{};
    row_.line = line_;
    row_.vendor = hex_id(inside.substr(0, colon), "vendor");
    const std::string_view product = inside.substr(colon + 1);
    if (product == "*") row_.any_product = true;
    else row_.product = hex_id(product, "product");
    open_ = section::row;
  }

  std::uint16_t hex_id(std::string_view text, const char* what) const {
    std::uint32_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, 16);
    if (text.size() != 4 || ec != std::errc() || end != text.data() + text.size())
      fail(std::string("the ") + what + " id " + quote_word(text) + " is not four hex digits");
    return static_cast<std::uint16_t>(value);
  }

  void entry(std::string_view content) {
    if (open_ == section::none) fail("a key before the first [VENDOR:PRODUCT] row");
    const std::size_t colon = content.find(':');
    if (colon == std::string_view::npos) fail("expected KEY: VALUE, not " + quote_word(content));
    const std::string key(trimmed(content.substr(0, colon)));
    const std::string_view value = trimmed(content.substr(colon + 1));
    if (std::find(seen_.begin(), seen_.end(), key) != seen_.end()) fail(quote_word(key) + " is given twice in this row");
    seen_.push_back(key);
    if (value.empty()) fail(quote_word(key) + " has no value");
    if (open_ == section::layout) {
      if (const std::string fault = set_vendor_layout_key(layout_, key, value); !fault.empty()) fail(quote_word(key) + " " + fault);
      return;
    }
    if (key == "name") row_.name = value;
    else if (key == "source") row_.source = value;
    else if (key == "why") row_.why = value;
    else if (key == "firmware") row_.firmware_prefix = firmware_prefix(value);
    else if (key == "firmware string") row_.firmware_string = static_cast<std::uint8_t>(number(value, key, 1, 255));
    else if (key == "descriptor length") row_.descriptor_length = static_cast<std::size_t>(number(value, key, 1, max_descriptor_bytes));
    else if (key == "descriptor") replacement_descriptor(value);
    else if (key == "fixes") row_.fixes = fixes(value);
    else if (key == "x max") row_.x_max = number(value, key, 1, max_logical);
    else if (key == "y max") row_.y_max = number(value, key, 1, max_logical);
    else if (key == "pressure max") row_.pressure_max = number(value, key, 1, max_logical);
    else if (key == "size mm") size_mm(value);
    else if (key == "proximity timeout ms") row_.proximity_timeout_us = static_cast<std::uint32_t>(number(value, key, 1, 10000) * 1000);
    else if (key == "mode switch") mode_switch(value);
    else if (key == "mode layout") mode_layout(value);
    else if (key == "invert bit") row_.invert_is_barrel2 = is_barrel2(value, "invert");
    else if (key == "eraser bit") row_.eraser_is_barrel2 = is_barrel2(value, "eraser");
    else fail("unknown key " + quote_word(key) + " (" + known_keys + ")");
  }

  // `barrel2`, or the bit's own meaning (`invert`, `eraser`): what the pen's firmware uses it for.
  bool is_barrel2(std::string_view value, const char* own) const {
    if (value != "barrel2" && value != own) fail(std::string(own) + " bit is " + own + " or barrel2; not " + quote_word(value));
    return value == "barrel2";
  }

  std::string firmware_prefix(std::string_view value) const {
    if (value.back() != '*') fail("firmware is a prefix ending in *, such as HUION_*; not " + quote_word(value));
    return std::string(value.substr(0, value.size() - 1));
  }

  std::uint32_t fixes(std::string_view value) const {
    std::uint32_t out = 0;
    for (const std::string_view w : words(value)) {
      const std::uint32_t fix = w == "swap_xy" ? row_fix::swap_xy
                                : w == "flip_x" ? row_fix::flip_x
                                : w == "flip_y" ? row_fix::flip_y
                                : w == "flip_tilt_y" ? row_fix::flip_tilt_y
                                                     : 0;
      if (fix == 0) fail("unknown fix " + quote_word(w) + " (swap_xy, flip_x, flip_y, flip_tilt_y)");
      if (out & fix) fail("the fix " + quote_word(w) + " is given twice");
      out |= fix;
    }
    return out;
  }

  std::int64_t number(std::string_view value, const std::string& key, std::int64_t least, std::int64_t most) const {
    std::int64_t n = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || end != value.data() + value.size() || n < least || n > most)
      fail(quote_word(key) + " is " + quote_word(value) + "; it takes a whole number from " + std::to_string(least) + " to " + std::to_string(most));
    return n;
  }

  void mode_switch(std::string_view value) {
    const std::vector<std::string_view> w = words(value);
    const std::string_view kind = w.front();
    if (kind == "string") {
      if (w.size() != 2) fail("mode switch: string takes one string descriptor index, such as 'string 200'");
      row_.mode_switch = ModeSwitch::string_descriptor;
      row_.mode_bytes = {static_cast<std::uint8_t>(number(w[1], "mode switch: string", 1, 255))};
      return;
    }
    if (kind != "feature" && kind != "output") fail("mode switch is feature, output or string; not " + quote_word(kind));
    if (w.size() < 2 || w.size() > max_mode_bytes + 1)
      fail("mode switch: " + std::string(kind) + " takes 1 to " + std::to_string(max_mode_bytes) + " hex bytes, the report ID first");
    row_.mode_switch = kind == "feature" ? ModeSwitch::feature_report : ModeSwitch::output_report;
    row_.mode_bytes.clear();
    for (std::size_t i = 1; i < w.size(); ++i) row_.mode_bytes.push_back(hex_byte(w[i], "mode switch"));
  }

  // Hex bytes that parse as a report descriptor.
  void replacement_descriptor(std::string_view value) {
    const std::vector<std::string_view> w = words(value);
    if (w.size() > static_cast<std::size_t>(max_descriptor_bytes)) fail("descriptor: more than " + std::to_string(max_descriptor_bytes) + " bytes");
    row_.descriptor.clear();
    for (const std::string_view b : w) row_.descriptor.push_back(hex_byte(b, "descriptor"));
    try {
      parse_descriptor(row_.descriptor);
    } catch (const HidError& e) {
      fail(std::string("descriptor: ") + e.what());
    }
  }

  std::uint8_t hex_byte(std::string_view text, const char* key) const {
    const std::optional<std::uint8_t> byte = table_text::hex_byte(text);
    if (!byte) fail(std::string(key) + ": " + quote_word(text) + " is not a hex byte");
    return *byte;
  }

  // WIDTH x HEIGHT, as decimals.
  void size_mm(std::string_view value) {
    const std::vector<std::string_view> w = words(value);
    const auto mm = [&](std::string_view text, double& out) {
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
      return ec == std::errc() && end == text.data() + text.size() && out > 0.0 && out < 10000.0;
    };
    if (w.size() != 3 || w[1] != "x" || !mm(w[0], row_.width_mm) || !mm(w[2], row_.height_mm))
      fail("size mm is WIDTH x HEIGHT in mm, each above 0 and under 10000, such as 152.4 x 95.25; not " + quote_word(value));
  }

  // descriptor, uclogic v2, or the name of a [layout NAME] section, found once the table is read.
  void mode_layout(std::string_view value) {
    if (value == "uclogic v2") row_.mode_layout = ModeLayout::uclogic_v2;
    else if (value != "descriptor") {
      row_.mode_layout = ModeLayout::vendor;
      layout_name_ = value;
    }
  }

  void finish(std::vector<DeviceRow>& rows, std::vector<VendorLayout>& layouts) {
    const section open = open_;
    open_ = section::none;
    if (open == section::layout) {
      if (const std::string fault = vendor_layout_fault(layout_); !fault.empty())
        throw HidError(name_ + ":" + std::to_string(layout_.line) + ": the layout " + quote_word(layout_.name) + " " + fault);
      for (const VendorLayout& l : layouts)
        if (l.name == layout_.name)
          throw HidError(name_ + ":" + std::to_string(layout_.line) + ": a second layout " + quote_word(layout_.name) + " (the first at line " +
                         std::to_string(l.line) + ")");
      layouts.push_back(std::move(layout_));
      return;
    }
    if (open != section::row) return;
    const auto missing = [&](const std::string& value, const char* key) {
      if (value.empty()) fail_row(std::string("has no ") + key);
    };
    missing(row_.name, "name");
    missing(row_.source, "source (where its facts came from)");
    missing(row_.why, "why (what goes wrong without it)");
    if (row_.mode_layout == ModeLayout::uclogic_v2 && row_.mode_switch != ModeSwitch::string_descriptor)
      fail_row("has mode layout: uclogic v2 without its mode switch: string 200 (the layout's parameters come from that string)");
    if (row_.mode_switch == ModeSwitch::string_descriptor && row_.mode_layout == ModeLayout::descriptor)
      fail_row("has a string descriptor mode switch without the mode layout it gives (uclogic v2 or a vendor layout)");
    if (row_.mode_layout == ModeLayout::vendor && (row_.x_max == 0 || row_.y_max == 0 || row_.pressure_max == 0))
      fail_row("has the vendor layout " + quote_word(layout_name_) + " without x max, y max and pressure max (no descriptor gives them)");
    if (!row_.descriptor.empty() && row_.descriptor_length == 0)
      fail_row("replaces the descriptor without descriptor length (the kernel replaces only a descriptor of the length it knows)");
    if (row_.firmware_prefix.empty() != (row_.firmware_string == 0))
      fail_row("has firmware and firmware string together or not at all (the prefix, and the string descriptor that holds it)");
    for (const DeviceRow& r : rows)
      if (r.vendor == row_.vendor && r.any_product == row_.any_product && r.product == row_.product &&
          r.firmware_prefix == row_.firmware_prefix && r.descriptor_length == row_.descriptor_length)
        fail_row("matches the same devices as the row at line " + std::to_string(r.line));
    if (row_.mode_layout == ModeLayout::vendor) pending_layouts_.push_back({rows.size(), layout_name_});
    rows.push_back(std::move(row_));
  }

  // A row may name a layout given further down the table.
  void resolve_layouts(std::vector<DeviceRow>& rows, const std::vector<VendorLayout>& layouts) const {
    for (const auto& pending : pending_layouts_) {
      const std::string& name = pending.second;
      DeviceRow& row = rows[pending.first];
      const auto found = std::find_if(layouts.begin(), layouts.end(), [&](const VendorLayout& l) { return l.name == name; });
      if (found == layouts.end()) {
        std::string known = "descriptor, uclogic v2";
        for (const VendorLayout& l : layouts) known += ", " + l.name;
        throw HidError(name_ + ":" + std::to_string(row.line) + ": the row " + row.match_text() + " has the mode layout " + quote_word(name) +
                       ", which the table does not lay out (" + known + ")");
      }
      row.vendor_layout = static_cast<std::size_t>(found - layouts.begin());
    }
  }

  const std::string& name_;
  std::size_t line_ = 0;
  enum class section : std::uint8_t { none, row, layout };
  DeviceRow row_;
  VendorLayout layout_;
  std::string layout_name_;
  section open_ = section::none;
  std::vector<std::string> seen_;
  std::vector<std::pair<std::size_t, std::string>> pending_layouts_;
};

}  // namespace

std::string DeviceRow::match_text() const {
  char id[16];
  std::snprintf(id, sizeof id, "%04x:", vendor);
  std::string text = id;
  if (any_product) {
    text += "*";
  } else {
    std::snprintf(id, sizeof id, "%04x", product);
    text += id;
  }
  if (!firmware_prefix.empty()) text += " firmware " + firmware_prefix + "*";
  if (descriptor_length != 0) text += " descriptor of " + std::to_string(descriptor_length) + " bytes";
  return text;
}

DeviceTable DeviceTable::parse(std::string_view text, const std::string& name) {
  DeviceTable table;
  TableReader(name).read(text, table.rows_, table.layouts_);
  return table;
}

const DeviceRow* DeviceTable::find(std::uint16_t vendor, std::uint16_t product, std::string_view firmware,
                                   std::size_t descriptor_length) const {
  const DeviceRow* best = nullptr;
  const auto more_specific = [](const DeviceRow& a, const DeviceRow& b) {
    if (a.any_product != b.any_product) return !a.any_product;
    if ((a.descriptor_length != 0) != (b.descriptor_length != 0)) return a.descriptor_length != 0;
    return a.firmware_prefix.size() > b.firmware_prefix.size();
  };
  for (const DeviceRow& row : rows_)
    if (row.matches(vendor, product, firmware, descriptor_length) && (best == nullptr || more_specific(row, *best))) best = &row;
  return best;
}

std::vector<std::uint8_t> DeviceTable::firmware_strings(std::uint16_t vendor, std::uint16_t product) const {
  std::vector<std::uint8_t> indices;
  for (const DeviceRow& row : rows_)
    if (row.firmware_string != 0 && row.matches(vendor, product, row.firmware_prefix) &&
        std::find(indices.begin(), indices.end(), row.firmware_string) == indices.end())
      indices.push_back(row.firmware_string);
  return indices;
}

const DeviceTable& shipped_device_table() {
  static const DeviceTable table = DeviceTable::parse(shipped_device_table_text(), "assets/tablets/devices.txt");
  return table;
}

}  // namespace sks::hid
