#include "engine/hid/pen_events.hpp"

#include "engine/input/quantize.hpp"

namespace sks::hid {

using input::EventKind;
using input::InputEvent;

TabletShape tablet_shape(const PenLayout& pens) {
  TabletShape shape;
  if (!pens.reports.empty()) shape.aspect = tablet_aspect(pens.reports.front());
  for (const PenReport& r : pens.reports)
    if (r.pressure.present()) shape.has_pressure = true;
  return shape;
}

PenEventMapper::PenEventMapper(const PenMappingSettings& settings, const TabletShape& shape)
    : settings_(settings), shape_(shape), tip_(settings.pressure) {
  check_tablet_area(settings.area);
  check_pressure_settings(settings.pressure);
}

InputEvent PenEventMapper::event(EventKind kind, const PenSample& s, double pressure) const {
  InputEvent e;
  e.kind = kind;
  const CanvasPoint p = tablet_to_canvas(s.x, s.y, settings_.area, shape_.aspect);
  e.x = input::quantize_position(p.x);
  e.y = input::quantize_position(p.y);
  e.pressure = input::quantize_pressure(pressure);
  if (s.has_tilt) {
    e.tilt_x = input::quantize_tilt(s.tilt_x);
    e.tilt_y = input::quantize_tilt(s.tilt_y);
  }
  const bool touching = kind == EventKind::pen_down || kind == EventKind::pen_move;
  if (kind != EventKind::pen_leave) e.pen_flags |= input::pen_flag::in_range;
  if (touching) e.pen_flags |= input::pen_flag::tip;
  if (s.barrel && kind != EventKind::pen_leave) e.pen_flags |= input::pen_flag::barrel;
  if (s.barrel2 && kind != EventKind::pen_leave) e.pen_flags |= input::pen_flag::barrel2;
  if (eraser_) e.pen_flags |= input::pen_flag::eraser;
  e.time_us = s.time_us;
  return e;
}

// Up (when touching) and leave for the tool in range, at its last place.
void PenEventMapper::leave(const PenSample& s, std::vector<InputEvent>& out) {
  PenSample at = last_;
  at.time_us = s.time_us;
  if (tip_.down()) out.push_back(event(EventKind::pen_up, at, 0.0));
  out.push_back(event(EventKind::pen_leave, at, 0.0));
  tip_.reset();
  in_range_ = false;
}

void PenEventMapper::map(const PenSample& s, std::vector<InputEvent>& out) {
  if (in_range_ && (!s.in_range || s.eraser != eraser_)) leave(s, out);
  if (!s.in_range) return;
  eraser_ = s.eraser;
  in_range_ = true;
  const bool was_down = tip_.down();
  const bool down = shape_.has_pressure ? tip_.update(s.pressure) : s.tip;
  if (!shape_.has_pressure) {
    if (down) tip_.update(1.0);
    else tip_.reset();
  }
  // Without a pressure axis a touching tip is full pressure, as the mouse is.
  const double pressure = !down ? 0.0 : (shape_.has_pressure ? tip_.stroke_pressure(s.pressure) : 1.0);
  const EventKind kind = down ? (was_down ? EventKind::pen_move : EventKind::pen_down)
                              : (was_down ? EventKind::pen_up : EventKind::pen_hover);
  out.push_back(event(kind, s, pressure));
  last_ = s;
}

}  // namespace sks::hid
