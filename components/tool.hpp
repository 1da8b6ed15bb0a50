#pragma once
// The contour studio's tool: where the pen is, the radius it would draw with, and the operator a
// stroke started there would begin (seed 000 §4: the operator follows from where a stroke starts,
// so the tool shows it before the pen touches).

#include <cstdint>
#include <tuple>

#include <glm/vec2.hpp>

#include "components/component_ids.hpp"

namespace sks {

enum class StrokeOperator : std::uint8_t { none, structuring, posturing, removal };

struct Tool {
  static constexpr std::uint16_t component_id = component_ids::tool;
  static constexpr const char* component_name = "Tool";

  glm::vec2 position{0.0f};  // canvas pixels; on the contour when posturing (magnetic attraction)
  float radius = 0.0f;       // structuring and removal: the weight a branch or cut starts with, or the tip's
  std::uint8_t would_start = static_cast<std::uint8_t>(StrokeOperator::none);  // a StrokeOperator
  bool drawing = false;      // a stroke it started is going on

  StrokeOperator op() const { return static_cast<StrokeOperator>(would_start); }

  static constexpr auto fields() {
    return std::make_tuple(&Tool::position, &Tool::radius, &Tool::would_start, &Tool::drawing);
  }
};

}  // namespace sks
