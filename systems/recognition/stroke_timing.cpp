#include "systems/recognition/stroke_timing.hpp"

#include <cstddef>

namespace sks::recognition {

bool timing_is_trustworthy(const StrokePoints& points) {
  if (points.size() < 3 || !(points.back().t_ms > points.front().t_ms)) return false;
  std::size_t moving = 0, bursts = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double dt = points[i].t_ms - points[i - 1].t_ms;
    if (dt < 0.0) return false;
    if (points[i].x == points[i - 1].x && points[i].y == points[i - 1].y) continue;
    ++moving;
    if (dt < burst_interval_ms) ++bursts;
  }
  return moving > 0 && static_cast<double>(bursts) <= max_burst_share * static_cast<double>(moving);
}

}  // namespace sks::recognition
