#include "systems/structuring/stroke_operator.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "systems/structuring/carving.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "systems/structuring/structuring.hpp"

namespace sks::contour {

namespace {

constexpr int snapping_newton_steps = 4;

// Where the pen is drawn to, and how far it is from there.
struct NearestContour {
  bool found = false;
  glm::dvec2 point{0.0};
  double distance = 0.0;
};

NearestContour nearest_contour(const SkeletonField& shape, const Contour* contour, glm::dvec2 p, double value) {
  if (value > 0.0) {
    const double distance = dimension_at(shape, p);
    return {true, project_onto_contour(shape, p, snapping_newton_steps, 0.5 * shape.min_weight()), distance};
  }
  // Beyond the field's reach the gradient says nothing: the nearest contour sample does.
  if (contour == nullptr) return {};
  const ContourNearest sample = nearest_on_contour(*contour, glm::vec2(p));
  if (!sample.found) return {};
  return {true, project_onto_contour(shape, glm::dvec2(sample.point), snapping_newton_steps, 0.5 * shape.min_weight()),
          static_cast<double>(sample.distance)};
}

}  // namespace

double posturing_band(const SkeletonField& shape, glm::dvec2 on_contour) {
  const double slope = glm::length(shape.sample(on_contour).gradient);
  // Where parts meet the field flattens and the estimate grows without bound: no part is wider
  // than the heaviest weight.
  const double radius = slope > 0.0 ? std::min(7.0 / (3.0 * slope), shape.max_weight()) : 0.0;
  return std::max(least_posturing_band, posturing_band_per_radius * radius);
}

OperatorChoice choose_operator(const SkeletonField& shape, const Contour* contour, glm::vec2 p) {
  OperatorChoice choice{StrokeOperator::removal, 0.0f, p};
  if (shape.empty()) return choice;
  const glm::dvec2 at(p);
  const double value = shape.value(at);
  const NearestContour nearest = nearest_contour(shape, contour, at, value);
  if (!nearest.found) return choice;
  choice.distance = static_cast<float>(nearest.distance);
  const bool inside = value > iso_value;
  const bool in_band = nearest.distance < posturing_band(shape, nearest.point) && (!inside || value <= outer_half_field);
  if (in_band) {
    choice.op = StrokeOperator::posturing;
    choice.snapped = glm::vec2(nearest.point);
  } else if (inside) {
    choice.op = StrokeOperator::structuring;
  }
  return choice;
}

}  // namespace sks::contour
