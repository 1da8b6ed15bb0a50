#include "systems/contour/stroke_operator.hpp"

#include "systems/contour/contour_extraction.hpp"
#include "systems/contour/structuring.hpp"

namespace sks::contour {

namespace {
constexpr int snapping_newton_steps = 4;
}  // namespace

OperatorChoice choose_operator(const SkeletonField& shape, glm::vec2 p) {
  OperatorChoice choice{StrokeOperator::removal, 0.0f, p};
  if (shape.empty() || shape.value(glm::dvec2(p)) <= 0.0) return choice;  // beyond the shape's reach
  choice.distance = static_cast<float>(dimension_at(shape, glm::dvec2(p)));
  if (choice.distance < contour_snapping_distance) {
    choice.op = StrokeOperator::posturing;
    choice.snapped = glm::vec2(project_onto_contour(shape, glm::dvec2(p), snapping_newton_steps, 0.5 * shape.min_weight()));
  } else if (shape.value(glm::dvec2(p)) > iso_value) {
    choice.op = StrokeOperator::structuring;
  }
  return choice;
}

}  // namespace sks::contour
