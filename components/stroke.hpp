#pragma once
// A pen or pointer stroke: its samples with pressure, tilt and device time, in canvas pixels.

#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

#include "components/component_ids.hpp"

namespace sks {

struct StrokePoint {
  glm::vec2 position{0.0f};  // canvas pixels, origin top-left, y down
  float pressure = 0.0f;     // 0..1
  glm::vec2 tilt{0.0f};      // degrees
  std::uint64_t time_us = 0;

  static constexpr auto fields() {
    return std::make_tuple(&StrokePoint::position, &StrokePoint::pressure, &StrokePoint::tilt, &StrokePoint::time_us);
  }
};

enum class StrokeKind : std::uint8_t { ink = 0, eraser = 1 };

struct Stroke {
  static constexpr std::uint16_t component_id = component_ids::stroke;
  static constexpr const char* component_name = "Stroke";

  std::vector<StrokePoint> points;
  std::uint32_t sequence = 0;  // creation order: draw order and undo order
  StrokeKind kind = StrokeKind::ink;
  bool finished = false;
  bool hidden = false;  // undone or erased; kept so that redo and undo bring it back
  float width = 6.0f;   // pixels at full pressure
  // The box around the points' positions, kept as points are added (add_point), so that the
  // eraser passes a stroke it cannot reach without looking at its points.
  glm::vec2 low{0.0f};
  glm::vec2 high{0.0f};

  static constexpr auto fields() {
    return std::make_tuple(&Stroke::points, &Stroke::sequence, &Stroke::kind, &Stroke::finished, &Stroke::hidden,
                           &Stroke::width, &Stroke::low, &Stroke::high);
  }
};

inline void add_point(Stroke& stroke, const StrokePoint& p) {
  stroke.low = stroke.points.empty() ? p.position : glm::min(stroke.low, p.position);
  stroke.high = stroke.points.empty() ? p.position : glm::max(stroke.high, p.position);
  stroke.points.push_back(p);
}

// Half the drawn width at a sample: a light touch still leaves a visible line.
inline float stroke_radius(const Stroke& stroke, float pressure) {
  return 0.5f * stroke.width * (0.25f + 0.75f * pressure);
}

}  // namespace sks
