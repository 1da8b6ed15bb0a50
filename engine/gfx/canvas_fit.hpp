#pragma once
// Where the fixed 1280x720 canvas lands in a window or framebuffer of any size: scaled uniformly
// to fit, centred, with bars on the sides that are too long. The renderer draws through this
// mapping and the platform maps the cursor back through its inverse, so the pointer drawn on the
// canvas always sits under the system cursor, whatever the window's aspect.

namespace sks::gfx {

inline constexpr int canvas_width = 1280;
inline constexpr int canvas_height = 720;

struct CanvasFit {
  int x = 0;       // left edge of the canvas in target pixels
  int y = 0;       // top edge of the canvas in target pixels (y down)
  int width = 0;   // canvas size in target pixels
  int height = 0;
};

// The largest centred rectangle of the canvas' aspect that fits target_width x target_height.
// A target with no area gives a fit with no area.
CanvasFit fit_canvas(int target_width, int target_height);

struct CanvasPoint {
  double x = 0.0;
  double y = 0.0;
};

// Target pixels (y down, e.g. a cursor position in window coordinates) -> canvas pixels.
// Points on the bars land outside 0..1280 x 0..720.
CanvasPoint target_to_canvas(const CanvasFit& fit, double target_x, double target_y);

}  // namespace sks::gfx
