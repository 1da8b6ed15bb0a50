#include "systems/recognition/rubine_features.hpp"

#include <algorithm>
#include <cmath>

#include "systems/recognition/point_filter.hpp"
#include "engine/core/portable_math.hpp"

namespace sks::recognition {

FeatureVector rubine_features(const StrokePoints& points) {
  FeatureVector f{};
  if (points.empty()) return f;
  const StrokePoint& first = points.front();
  const StrokePoint& last = points.back();
  // A stroke of two points has no third: its last point gives the initial direction.
  const StrokePoint& third = points[std::min<std::size_t>(2, points.size() - 1)];
  const double ix = third.x - first.x;
  const double iy = third.y - first.y;
  const double initial = std::sqrt(ix * ix + iy * iy);
  if (initial > 0.0) {
    f[0] = ix / initial;
    f[1] = iy / initial;
  }
  double min_x = first.x, max_x = first.x, min_y = first.y, max_y = first.y;
  for (const StrokePoint& p : points) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  const double w = max_x - min_x;
  const double h = max_y - min_y;
  f[2] = std::sqrt(w * w + h * h);
  f[3] = portable_atan2(h, w);
  const double ex = last.x - first.x;
  const double ey = last.y - first.y;
  f[4] = std::sqrt(ex * ex + ey * ey);
  if (f[4] > 0.0) {
    f[5] = ex / f[4];
    f[6] = ey / f[4];
  }
  double previous_dx = 0.0, previous_dy = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double dx = points[i].x - points[i - 1].x;
    const double dy = points[i].y - points[i - 1].y;
    const double dt = points[i].t_ms - points[i - 1].t_ms;
    const double step2 = dx * dx + dy * dy;
    f[7] += std::sqrt(step2);
    if (i >= 2) {
      const double turn = portable_atan2(dx * previous_dy - previous_dx * dy, dx * previous_dx + dy * previous_dy);
      f[8] += turn;
      f[9] += std::fabs(turn);
      f[10] += turn * turn;
    }
    if (dt > 0.0) f[11] = std::max(f[11], step2 / (dt * dt));
    previous_dx = dx;
    previous_dy = dy;
  }
  f[12] = last.t_ms - first.t_ms;
  return f;
}

FeatureVector stroke_features(const StrokePoints& raw_points) { return rubine_features(filter_close_points(raw_points)); }

}  // namespace sks::recognition
