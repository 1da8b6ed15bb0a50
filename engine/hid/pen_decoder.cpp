#include "engine/hid/pen_decoder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/field_value.hpp"
#include "engine/hid/uclogic.hpp"

namespace sks::hid {

namespace {

std::optional<std::int64_t> read(const PenValue& v, std::span<const std::uint8_t> report) {
  if (!v.present()) return std::nullopt;
  const std::optional<std::uint32_t> raw = read_bits(report, v.bit_offset, v.bit_size);
  if (!raw) return std::nullopt;
  std::int64_t value = static_cast<std::int64_t>(*raw);
  if (v.is_signed && ((*raw >> (v.bit_size - 1)) & 1u)) value -= std::int64_t{1} << v.bit_size;
  if (v.high_bit_size > 0)
    if (const std::optional<std::uint32_t> high = read_bits(report, v.high_bit_offset, v.high_bit_size))
      value |= static_cast<std::int64_t>(*high) << v.bit_size;
  return v.negated ? -value : value;
}

bool any_holds(const std::vector<ByteTest>& tests, std::span<const std::uint8_t> report) {
  for (const ByteTest& t : tests)
    if (t.holds(report[t.byte])) return true;
  return false;
}

bool all_hold(const std::vector<ByteTest>& tests, std::span<const std::uint8_t> report) {
  for (const ByteTest& t : tests)
    if (!t.holds(report[t.byte])) return false;
  return true;
}

// The descriptor declares the input report `id` (0: reports without IDs) and found no pen in it: a
// vendor mode's report hidden in a vendor blob (often declared shorter than the mode sends it).
bool declares_without_pen(const ReportLayout& layout, const PenLayout& pens, bool with_id, std::uint8_t id) {
  return layout.uses_report_ids == with_id && pens.find(id) == nullptr && layout.find(ReportKind::input, with_id ? id : 0) != nullptr;
}

bool bit(const PenValue& v, std::span<const std::uint8_t> report) {
  const std::optional<std::int64_t> value = read(v, report);
  return value && *value != 0;
}

double clamp01(double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); }

// Descriptors lie (pressure past its maximum, X past the panel): values are clamped to the range.
double normalise(std::int64_t value, std::int64_t min, std::int64_t max) {
  return clamp01(static_cast<double>(value - min) / static_cast<double>(max - min));
}

double tilt_degrees(const PenValue& v, std::int64_t raw) {
  const std::int64_t clamped = raw < v.logical_min ? v.logical_min : (raw > v.logical_max ? v.logical_max : raw);
  const double degrees = v.degrees_offset + v.degrees_per_unit * static_cast<double>(clamped);
  if (!std::isfinite(degrees)) return 0.0;
  return degrees < -90.0 ? -90.0 : (degrees > 90.0 ? 90.0 : degrees);
}

}  // namespace

const char* to_string(ReportStatus status) {
  switch (status) {
    case ReportStatus::pen: return "pen";
    case ReportStatus::not_pen: return "not a pen report";
    case ReportStatus::unknown_id: return "unknown report ID";
    case ReportStatus::too_short: return "shorter than its descriptor";
  }
  return "?";
}

PenDecoder::PenDecoder(const ReportLayout& layout, const DeviceIdentity& device, const DeviceTable& table)
    : row_(table.find(device.vendor, device.product, device.firmware, device.descriptor_length)) {
  // A row's replacement descriptor is read instead of the device's own, which is not read at all.
  const std::optional<ReportLayout> replaced =
      row_ != nullptr && !row_->descriptor.empty() ? std::optional<ReportLayout>(parse_descriptor(row_->descriptor)) : std::nullopt;
  const ReportLayout& read_layout = replaced ? *replaced : layout;
  pens_ = find_pens(read_layout);
  if (row_ != nullptr) use_mode_layout(read_layout, table, device.switched);
  uclogic_v2_ = is_uclogic_v2_layout(pens_);
  if (row_ != nullptr && row_->proximity_timeout_us != 0) timeout_us_ = row_->proximity_timeout_us;
}

void PenDecoder::use_mode_layout(const ReportLayout& layout, const DeviceTable& table, bool switched) {
  if (row_->mode_layout == ModeLayout::vendor) {
    const VendorLayout& vendor = table.layouts()[row_->vendor_layout];
    if (!switched && !declares_without_pen(layout, pens_, vendor.has_report_id, vendor.pen.report_id)) return;
    pens_.uses_report_ids = vendor.has_report_id;
    pens_.reports = {vendor_pen_report(vendor, row_->x_max, row_->y_max, row_->pressure_max)};
    vendor_layout_ = &vendor;
    return;
  }
  // UC-Logic v2 without its string's parameters (a capture): the row's maxima and size give them.
  if (row_->mode_layout != ModeLayout::uclogic_v2 || row_->x_max == 0 || row_->y_max == 0 || row_->pressure_max == 0 ||
      row_->width_mm <= 0.0 || !declares_without_pen(layout, pens_, true, 8))
    return;
  UclogicV2Params params;
  params.x_max = static_cast<std::uint32_t>(row_->x_max);
  params.y_max = static_cast<std::uint32_t>(row_->y_max);
  params.pressure_max = static_cast<std::uint16_t>(std::min<std::int64_t>(row_->pressure_max, 0xffff));
  params.resolution_lpi = static_cast<std::uint16_t>(std::clamp(std::lround(static_cast<double>(row_->x_max) * 25.4 / row_->width_mm), 1l, 0xffffl));
  const std::bitset<256> declared = pens_.input_ids;
  pens_ = find_pens(parse_descriptor(uclogic_v2_descriptor(params)));
  pens_.input_ids |= declared;
}

std::string PenDecoder::reading() const {
  if (uclogic_v2_) return "UC-Logic v2 mode";
  if (vendor_layout_ != nullptr) return "vendor layout " + vendor_layout_->name;
  return {};
}

ReportStatus PenDecoder::decode(std::span<const std::uint8_t> report, std::uint64_t time_us, PenSample& sample) {
  if (pens_.uses_report_ids && report.empty()) return ReportStatus::too_short;
  const std::uint8_t id = pens_.uses_report_ids ? report[0] : 0;
  const PenReport* pen = pens_.find(id);
  if (pen == nullptr) return pens_.input_ids.test(id) ? ReportStatus::not_pen : ReportStatus::unknown_id;
  std::array<std::uint8_t, uclogic_v2_report_bytes> rewritten{};
  if (uclogic_v2_ && id == 8) {
    if (report.size() < uclogic_v2_report_bytes) return ReportStatus::too_short;
    if (!rewrite_uclogic_v2_report(report, rewritten)) return ReportStatus::not_pen;
    report = rewritten;
  }
  if (report.size() < pen->byte_length) return ReportStatus::too_short;
  if (!all_hold(pen->pen_when, report) || any_holds(pen->not_pen_when, report)) return ReportStatus::not_pen;

  PenSample s;
  s.time_us = time_us;
  s.report_id = id;
  s.x_raw = read(pen->x, report).value_or(0);
  s.y_raw = read(pen->y, report).value_or(0);
  // A row's maxima mend its descriptor's; those of a row with a mode layout are that mode's, and
  // are in the layout already where it is used.
  const DeviceRow* mends = row_ != nullptr && row_->mode_layout == ModeLayout::descriptor ? row_ : nullptr;
  const std::int64_t x_max = mends && mends->x_max ? mends->x_max : pen->x.logical_max;
  const std::int64_t y_max = mends && mends->y_max ? mends->y_max : pen->y.logical_max;
  s.x = normalise(s.x_raw, pen->x.logical_min, x_max);
  s.y = normalise(s.y_raw, pen->y.logical_min, y_max);
  range_faults_.x += s.x_raw < pen->x.logical_min || s.x_raw > x_max;
  range_faults_.y += s.y_raw < pen->y.logical_min || s.y_raw > y_max;
  if (row_ != nullptr) {
    if (row_->fixes & row_fix::swap_xy) std::swap(s.x, s.y);
    if (row_->fixes & row_fix::flip_x) s.x = 1.0 - s.x;
    if (row_->fixes & row_fix::flip_y) s.y = 1.0 - s.y;
  }
  if (pen->pressure.present()) {
    s.pressure_raw = read(pen->pressure, report).value_or(0);
    const std::int64_t p_max = mends && mends->pressure_max ? mends->pressure_max : pen->pressure.logical_max;
    s.pressure = normalise(s.pressure_raw, pen->pressure.logical_min, p_max);
    range_faults_.pressure += s.pressure_raw < pen->pressure.logical_min || s.pressure_raw > p_max;
  }
  s.has_tilt = pen->tilt_x.present() || pen->tilt_y.present();
  if (pen->tilt_x.present()) s.tilt_x = tilt_degrees(pen->tilt_x, read(pen->tilt_x, report).value_or(0));
  if (pen->tilt_y.present()) s.tilt_y = tilt_degrees(pen->tilt_y, read(pen->tilt_y, report).value_or(0));
  if (row_ != nullptr && (row_->fixes & row_fix::flip_tilt_y)) s.tilt_y = -s.tilt_y;

  const bool eraser_bit = bit(pen->eraser, report);
  const bool invert_bit = bit(pen->invert, report);
  const bool eraser_is_barrel2 = row_ != nullptr && row_->eraser_is_barrel2;
  const bool invert_is_barrel2 = row_ != nullptr && row_->invert_is_barrel2;
  const bool eraser_end = eraser_bit && !eraser_is_barrel2;
  // The Eraser bit at zero pressure touches nothing: firmware that reports a hovering button
  // press through it would otherwise draw (or erase) in the air.
  const bool pressed = !pen->pressure.present() || s.pressure_raw > pen->pressure.logical_min;
  const bool eraser_touch = eraser_end && pressed;
  if (pen->tip.present())
    s.tip = bit(pen->tip, report) || eraser_touch;
  else
    s.tip = eraser_touch || (pen->pressure.present() && s.pressure_raw > pen->pressure.logical_min);
  s.eraser = eraser_end || (invert_bit && !invert_is_barrel2);
  s.barrel = bit(pen->barrel, report);
  s.barrel2 = bit(pen->barrel2, report) || (eraser_bit && eraser_is_barrel2) || (invert_bit && invert_is_barrel2);
  // Without an In Range usage the pen is in range while it reports; expire() ends the stay.
  s.in_range = pen->in_range.present() ? (bit(pen->in_range, report) || s.tip) : true;
  if (any_holds(pen->out_of_range_when, report)) s.in_range = false;
  if (!s.in_range) s.tip = false;

  in_range_ = s.in_range;
  last_ = s;
  sample = s;
  return ReportStatus::pen;
}

std::optional<PenSample> PenDecoder::expire(std::uint64_t now_us) {
  if (!in_range_ || now_us < last_.time_us || now_us - last_.time_us < timeout_us_) return std::nullopt;
  in_range_ = false;
  PenSample leave = last_;
  leave.time_us = last_.time_us + timeout_us_;
  leave.in_range = false;
  leave.tip = false;
  leave.barrel = false;
  leave.barrel2 = false;
  leave.pressure = 0.0;
  leave.pressure_raw = 0;
  leave.synthetic = true;
  return leave;
}

}  // namespace sks::hid
