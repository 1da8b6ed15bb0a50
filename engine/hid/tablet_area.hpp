#pragma once
// Where on the canvas a point of the tablet lands: a configurable area of the tablet (a
// sub-rectangle, in fractions of its active area) maps onto the 1280x720 canvas with the tablet's
// proportions kept, as Wacom's "force proportions" does. The largest rectangle of the canvas's
// aspect centred in the area covers the whole canvas; the rest of the area lies past the canvas
// edges and is clamped to them, so the pen never gets lost off-canvas and a circle stays round.

#include "engine/hid/pen_layout.hpp"

namespace sks::hid {

struct TabletArea {  // fractions of the active area, origin top-left, y down
  double left = 0.0;
  double top = 0.0;
  double right = 1.0;
  double bottom = 1.0;
};

// Throws std::runtime_error "tablet area ...: why" unless 0 <= left < right <= 1 and likewise for
// top and bottom.
void check_tablet_area(const TabletArea& area);

// Width over height of the tablet's active area: by its physical size when the descriptor gives
// one in cm or inches, else by its logical ranges (equal resolutions on both axes, as most
// tablets have). 1 when neither is usable.
double tablet_aspect(const PenReport& pen);

struct CanvasPoint {
  double x = 0.0;  // canvas pixels
  double y = 0.0;
};

inline constexpr double canvas_width = 1280.0;
inline constexpr double canvas_height = 720.0;

// `x`, `y`: a decoded sample's 0..1 position. The result is within the canvas.
CanvasPoint tablet_to_canvas(double x, double y, const TabletArea& area, double aspect);

}  // namespace sks::hid
