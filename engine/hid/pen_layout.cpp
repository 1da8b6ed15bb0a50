#include "engine/hid/pen_layout.hpp"

#include <cmath>

#include "engine/hid/usages.hpp"

namespace sks::hid {

namespace {

constexpr double pi = 3.14159265358979323846;

bool path_has(const ReportLayout& layout, int collection, std::uint32_t usage) {
  for (int c = collection; c >= 0 && c < static_cast<int>(layout.collections.size()); c = layout.collections[c].parent)
    if (layout.collections[c].usage == usage) return true;
  return false;
}

bool is_pen_context(const ReportLayout& layout, int collection) {
  if (path_has(layout, collection, usage::dg_finger)) return false;
  if (path_has(layout, collection, usage::dg_stylus) || path_has(layout, collection, usage::dg_puck)) return true;
  const std::uint32_t app = usage::equivalent(layout.application_of(collection));
  return app == usage::dg_pen || app == usage::dg_digitizer;
}

bool is_mouse_context(const ReportLayout& layout, int collection) {
  const std::uint32_t app = layout.application_of(collection);
  return app == usage::gd_mouse || app == usage::gd_pointer;
}

PenValue value_of(const Field& field, std::uint32_t element, bool with_id) {
  PenValue v;
  v.bit_offset = (with_id ? 8u : 0u) + field.bit_offset + element * field.bit_size;
  v.bit_size = field.bit_size > 32 ? 32 : field.bit_size;
  v.is_signed = field.is_signed();
  v.logical_min = field.logical_min;
  v.logical_max = field.logical_max;
  // Units 0x11 (cm) and 0x13 (inch) as hid-input reads them; any other unit is not a length.
  if ((field.unit == 0x11 || field.unit == 0x13) && field.physical_max > field.physical_min) {
    const double mm = static_cast<double>(field.physical_max - field.physical_min) * std::pow(10.0, field.unit_exponent) *
                      (field.unit == 0x11 ? 10.0 : 25.4);
    if (std::isfinite(mm) && mm > 0.0) v.length_mm = mm;
  }
  return v;
}

void set_once(PenValue& slot, const PenValue& value) {
  if (!slot.present()) slot = value;
}

// Gathers the pen values of the fields that pass `in_context`; the first field with a usage wins
// (Huion lists some usages twice, and a repeated last usage is a phantom).
template <class InContext>
PenReport gather(const ReportLayout& layout, const Report& report, bool as_mouse, InContext in_context) {
  PenReport pen;
  pen.report_id = report.id;
  pen.byte_length = report.byte_length(layout.uses_report_ids);
  pen.as_mouse = as_mouse;
  bool second_barrel = false;
  for (const Field& f : report.fields) {
    if (f.is_constant() || !f.is_variable() || !in_context(f.collection)) continue;
    const std::uint32_t listed = static_cast<std::uint32_t>(f.usages.size());
    for (std::uint32_t i = 0; i < f.count && i < listed; ++i) {
      const PenValue v = value_of(f, i, layout.uses_report_ids);
      switch (usage::equivalent(f.usages[i])) {
        case usage::gd_x:
          if (!f.is_relative() && f.range_valid()) set_once(pen.x, v);
          break;
        case usage::gd_y:
          if (!f.is_relative() && f.range_valid()) set_once(pen.y, v);
          break;
        case usage::dg_tip_pressure:
          if (f.range_valid()) set_once(pen.pressure, v);
          break;
        case usage::dg_x_tilt:
        case usage::dg_y_tilt: {
          if (!f.range_valid()) break;
          PenValue t = v;
          set_tilt_scale(f, t);
          set_once(usage::equivalent(f.usages[i]) == usage::dg_x_tilt ? pen.tilt_x : pen.tilt_y, t);
          break;
        }
        case usage::dg_tip_switch: set_once(pen.tip, v); break;
        case usage::dg_barrel_switch:
          if (pen.barrel.present() && !second_barrel) {
            set_once(pen.barrel2, v);
            second_barrel = true;
          }
          set_once(pen.barrel, v);
          break;
        case usage::dg_secondary_barrel_switch:
        case usage::dg_tablet_pick: set_once(pen.barrel2, v); break;
        case usage::dg_eraser: set_once(pen.eraser, v); break;
        case usage::dg_invert: set_once(pen.invert, v); break;
        case usage::dg_in_range: set_once(pen.in_range, v); break;
        case usage::button_1:
          if (as_mouse) set_once(pen.tip, v);
          break;
        case usage::button_2:
          if (as_mouse) set_once(pen.barrel, v);
          break;
        case usage::button_3:
          if (as_mouse) set_once(pen.barrel2, v);
          break;
        default: break;
      }
    }
  }
  return pen;
}

}  // namespace

void set_tilt_scale(const Field& field, PenValue& value) {
  const std::uint32_t unit = field.unit & 0xffu;
  const double logical = static_cast<double>(field.logical_max - field.logical_min);
  if ((unit == 0x14 || unit == 0x12) && field.physical_max != field.physical_min) {
    const double physical = static_cast<double>(field.physical_max - field.physical_min);
    double scale = std::pow(10.0, field.unit_exponent);
    if (unit == 0x12) scale *= 180.0 / pi;
    value.degrees_per_unit = physical / logical * scale;
    value.degrees_offset = (static_cast<double>(field.physical_min) - static_cast<double>(field.logical_min) * physical / logical) * scale;
    // An absurd exponent (a fuzzed or broken descriptor) says nothing; fall back to the logical range.
    if (std::isfinite(value.degrees_per_unit) && std::isfinite(value.degrees_offset) && value.degrees_per_unit != 0.0) return;
  }
  value.degrees_per_unit = 128.0 / logical;
  value.degrees_offset = -64.0 - static_cast<double>(field.logical_min) * value.degrees_per_unit;
}

PenLayout find_pens(const ReportLayout& layout) {
  PenLayout pens;
  pens.uses_report_ids = layout.uses_report_ids;
  for (const Report& report : layout.reports) {
    if (report.kind != ReportKind::input) continue;
    pens.input_ids.set(report.id);
    const PenReport digitizer = gather(layout, report, false, [&](int c) { return is_pen_context(layout, c); });
    if (digitizer.x.present() && digitizer.y.present() &&
        (digitizer.tip.present() || digitizer.pressure.present() || digitizer.in_range.present())) {
      pens.reports.push_back(digitizer);
      continue;
    }
    const PenReport mouse = gather(layout, report, true, [&](int c) { return is_mouse_context(layout, c); });
    if (mouse.x.present() && mouse.y.present() && (mouse.pressure.present() || mouse.in_range.present()))
      pens.reports.push_back(mouse);
  }
  return pens;
}

}  // namespace sks::hid
