#pragma once
// Which operator a stroke starts, from where it starts, with no mode (seed 000 §4): inside the
// shape, structuring; on or near the contour (within the snapping distance, on either side),
// posturing, with the pen drawn to the nearest contour point (magnetic attraction); outside,
// material removal.

#include <cstdint>

#include <glm/vec2.hpp>

#include "components/tool.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

// Within this distance of the contour a stroke grabs the contour (posturing), canvas pixels.
inline constexpr double contour_snapping_distance = 6.0;

struct OperatorChoice {
  StrokeOperator op = StrokeOperator::removal;
  float distance = 0.0f;  // to the contour along the gradient; for structuring, the branch's first weight
  glm::vec2 snapped{0.0f};  // posturing: the contour point the pen is drawn to; otherwise the point itself
};

OperatorChoice choose_operator(const SkeletonField& shape, glm::vec2 p);

}  // namespace sks::contour
