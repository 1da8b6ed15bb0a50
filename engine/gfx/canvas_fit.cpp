#include "engine/gfx/canvas_fit.hpp"

#include <algorithm>
#include <cmath>

namespace sks::gfx {

CanvasFit fit_canvas(int target_width, int target_height) {
  if (target_width <= 0 || target_height <= 0) return {};
  const double scale = std::min(static_cast<double>(target_width) / canvas_width,
                                static_cast<double>(target_height) / canvas_height);
  CanvasFit fit;
  fit.width = std::min(target_width, static_cast<int>(std::lround(canvas_width * scale)));
  fit.height = std::min(target_height, static_cast<int>(std::lround(canvas_height * scale)));
  fit.x = (target_width - fit.width) / 2;
  fit.y = (target_height - fit.height) / 2;
  return fit;
}

CanvasPoint target_to_canvas(const CanvasFit& fit, double target_x, double target_y) {
  if (fit.width <= 0 || fit.height <= 0) return {};
  return {(target_x - fit.x) * canvas_width / fit.width, (target_y - fit.y) * canvas_height / fit.height};
}

}  // namespace sks::gfx
