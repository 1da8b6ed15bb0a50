#pragma once
// Strokes drawn by formula for the recognition tests: lines, polylines and circles sampled every
// 10 ms (polylines: or `step_ms`), with an optional seeded wobble so that examples of a class are not identical.

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/core/prng.hpp"
#include "systems/recognition/stroke_points.hpp"

namespace sks::recognition::test {

struct Corner {
  double x;
  double y;
};

// Straight segments through the corners, `per_segment` samples each.
inline StrokePoints polyline(const std::vector<Corner>& corners, int per_segment = 10, double wobble = 0.0, std::uint64_t seed = 1,
                             double step_ms = 10.0) {
  Prng prng(seed);
  StrokePoints points;
  double t = 0.0;
  for (std::size_t s = 0; s + 1 < corners.size(); ++s)
    for (int i = s == 0 ? 0 : 1; i <= per_segment; ++i) {
      const double u = static_cast<double>(i) / per_segment;
      const double jx = wobble * (prng.next_unit_float() - 0.5);
      const double jy = wobble * (prng.next_unit_float() - 0.5);
      points.push_back({corners[s].x + u * (corners[s + 1].x - corners[s].x) + jx, corners[s].y + u * (corners[s + 1].y - corners[s].y) + jy, t});
      t += step_ms;
    }
  return points;
}

// A full circle from angle `start` (radians, y down), clockwise on screen when `clockwise`.
inline StrokePoints circle(double cx, double cy, double r, double start, bool clockwise, int samples = 40, double wobble = 0.0,
                           std::uint64_t seed = 1) {
  Prng prng(seed);
  StrokePoints points;
  for (int i = 0; i <= samples; ++i) {
    const double a = start + (clockwise ? 1.0 : -1.0) * 2.0 * 3.14159265358979323846 * i / samples;
    const double jr = wobble * (prng.next_unit_float() - 0.5);
    points.push_back({cx + (r + jr) * std::cos(a), cy + (r + jr) * std::sin(a), 10.0 * i});
  }
  return points;
}

}  // namespace sks::recognition::test
