#pragma once
// Small geometric helpers for strokes.

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "components/stroke.hpp"

namespace sks::systems {

inline float distance_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float length_squared = glm::dot(ab, ab);
  float t = length_squared > 0.0f ? glm::dot(p - a, ab) / length_squared : 0.0f;
  t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
  return glm::length(p - (a + t * ab));
}

// True when a disc of `radius` at `p` touches the drawn stroke.
inline bool disc_touches_stroke(const Stroke& stroke, glm::vec2 p, float radius) {
  const auto& pts = stroke.points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const StrokePoint& a = pts[i];
    const StrokePoint& b = i + 1 < pts.size() ? pts[i + 1] : pts[i];
    const float reach = radius + stroke_radius(stroke, a.pressure > b.pressure ? a.pressure : b.pressure);
    if (distance_to_segment(p, a.position, b.position) <= reach) return true;
  }
  return false;
}

}  // namespace sks::systems
