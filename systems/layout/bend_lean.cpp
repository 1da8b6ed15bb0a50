#include "systems/layout/bend_lean.hpp"

#include <cmath>

#include "engine/core/portable_math.hpp"

namespace sks::layout {

namespace {

constexpr double degrees = 180.0 / pi;
constexpr double negligible_lean = 1e-9;  // radians

}  // namespace

glm::dvec2 lean_of(const BuildingDeformation& deformation) {
  const double angle = deformation.bend_angle_deg / degrees, direction = deformation.bend_direction_deg / degrees;
  return {angle * portable_cos(direction), -angle * portable_sin(direction)};
}

BuildingDeformation with_lean(const BuildingDeformation& deformation, const glm::dvec2& lean, double stretch) {
  BuildingDeformation d = deformation;
  d.stretch = stretch;
  const double angle = std::sqrt(lean.x * lean.x + lean.y * lean.y);
  if (angle < negligible_lean) {
    d.bend_angle_deg = 0.0;
    return d;
  }
  d.bend_angle_deg = angle * degrees;
  double direction = portable_atan2(-lean.y, lean.x) * degrees;
  if (direction < 0.0) direction += 360.0;
  d.bend_direction_deg = direction;
  return d;
}

}  // namespace sks::layout
