#pragma once
// Decoded pen samples to the InputEvents a session records: pen down, move, up, hover and leave,
// in canvas pixels with pressure and tilt quantized (engine/input/quantize.hpp). The tip is
// logical (TipThreshold) on devices with pressure, the device's own tip elsewhere. The eraser end
// is its own tool: its events carry pen_flag::eraser, and a switch between the ends while in range
// passes through a leave, as Linux reports one tool at a time, so a stroke never changes tool.

#include <cstdint>
#include <vector>

#include "engine/hid/pen_sample.hpp"
#include "engine/hid/pressure_curve.hpp"
#include "engine/hid/tablet_area.hpp"
#include "engine/input/event.hpp"

namespace sks::hid {

struct PenMappingSettings {
  TabletArea area;
  PressureSettings pressure;
};

// What the mapping needs to know about the device, from its pen layout.
struct TabletShape {
  double aspect = 1.0;        // width over height of the active area
  bool has_pressure = false;  // the tip follows the pressure; without, the device's tip switch
};

TabletShape tablet_shape(const PenLayout& pens);

class PenEventMapper {
 public:
  // Throws std::runtime_error for settings out of range (check_tablet_area, check_pressure_settings).
  PenEventMapper(const PenMappingSettings& settings, const TabletShape& shape);

  // Appends this sample's events (none to four: up and leave of the old tool, then the new
  // tool's). Their tick is left 0 for whoever stamps it; time_us is the sample's.
  void map(const PenSample& sample, std::vector<input::InputEvent>& out);

  bool in_range() const { return in_range_; }
  bool tip_down() const { return tip_.down(); }

 private:
  input::InputEvent event(input::EventKind kind, const PenSample& s, double pressure) const;
  void leave(const PenSample& s, std::vector<input::InputEvent>& out);

  PenMappingSettings settings_;
  TabletShape shape_;
  TipThreshold tip_;
  bool in_range_ = false;
  bool eraser_ = false;  // the tool in range
  PenSample last_;
};

}  // namespace sks::hid
