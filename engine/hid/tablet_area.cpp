#include "engine/hid/tablet_area.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sks::hid {

namespace {

double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

bool in_unit(double v) { return v >= 0.0 && v <= 1.0; }

}  // namespace

void check_tablet_area(const TabletArea& a) {
  const std::string where = "tablet area " + std::to_string(a.left) + "," + std::to_string(a.top) + "," +
                            std::to_string(a.right) + "," + std::to_string(a.bottom) + ": ";
  if (!in_unit(a.left) || !in_unit(a.top) || !in_unit(a.right) || !in_unit(a.bottom))
    throw std::runtime_error(where + "each edge is a fraction of the tablet, 0 to 1");
  if (!(a.left < a.right) || !(a.top < a.bottom))
    throw std::runtime_error(where + "left must be less than right and top less than bottom");
}

double tablet_aspect(const PenReport& pen) {
  if (pen.x.length_mm > 0.0 && pen.y.length_mm > 0.0) return pen.x.length_mm / pen.y.length_mm;
  const double w = static_cast<double>(pen.x.logical_max - pen.x.logical_min);
  const double h = static_cast<double>(pen.y.logical_max - pen.y.logical_min);
  return w > 0.0 && h > 0.0 ? w / h : 1.0;
}

CanvasPoint tablet_to_canvas(double x, double y, const TabletArea& area, double aspect) {
  // In units of the tablet's height, so that both axes have the same scale.
  const double area_w = (area.right - area.left) * aspect;
  const double area_h = area.bottom - area.top;
  const double canvas_aspect = canvas_width / canvas_height;
  const double used_w = area_w / area_h > canvas_aspect ? area_h * canvas_aspect : area_w;
  const double used_h = used_w / canvas_aspect;
  const double left = 0.5 * (area.left + area.right) * aspect - 0.5 * used_w;
  const double top = 0.5 * (area.top + area.bottom) - 0.5 * used_h;
  const double u = (x * aspect - left) / used_w;
  const double v = (y - top) / used_h;
  if (!std::isfinite(u) || !std::isfinite(v)) return {};
  return {clamp(u * canvas_width, 0.0, canvas_width), clamp(v * canvas_height, 0.0, canvas_height)};
}

}  // namespace sks::hid
