#include "systems/recognition/point_filter.hpp"

namespace sks::recognition {

StrokePoints filter_close_points(const StrokePoints& points, double min_distance) {
  StrokePoints kept;
  kept.reserve(points.size());
  const double limit = min_distance * min_distance;
  for (const StrokePoint& p : points) {
    if (!kept.empty()) {
      const double dx = p.x - kept.back().x;
      const double dy = p.y - kept.back().y;
      if (dx * dx + dy * dy < limit) continue;
    }
    kept.push_back(p);
  }
  return kept;
}

}  // namespace sks::recognition
