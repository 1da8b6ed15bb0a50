#pragma once
// A gesture stroke as the recognizer sees it: positions in pixels and time in milliseconds since
// the first point, in drawing order.

#include <vector>

namespace sks::recognition {

struct StrokePoint {
  double x = 0.0;
  double y = 0.0;
  double t_ms = 0.0;
};

using StrokePoints = std::vector<StrokePoint>;

}  // namespace sks::recognition
