#pragma once
// Face of systems/structuring (tests/house_rules_test.cpp lists it): other capabilities may include it.
// Which operator a stroke starts, from where it starts, with no mode (seed 000 §4): inside the
// shape, structuring; on or near the contour (within the posturing band, on either side),
// posturing, with the pen drawn to the nearest contour point (magnetic attraction); outside,
// material removal.

#include <cstdint>

#include <glm/vec2.hpp>

#include "components/contour.hpp"
#include "components/tool.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

// The posturing band: a pen held near the contour lands within it, on either side. At least
// this many canvas pixels...
inline constexpr double least_posturing_band = 10.0;
// ...and this fraction of the part's radius there, so a large shape's band is wider.
inline constexpr double posturing_band_per_radius = 0.15;
// Inside, the band covers at most the outer half of a part's radius, so a stroke from the axis of
// a thin part still grows a detail from it. On a long edge of weight s the field at distance u*s
// from the axis is ((1 - u^2/4) / (3/4))^(7/2); at u = 1/2 that is (5/4)^(7/2).
inline constexpr double outer_half_field = 2.1836601965729320;

struct OperatorChoice {
  StrokeOperator op = StrokeOperator::removal;
  float distance = 0.0f;  // to the contour along the gradient; for structuring, the branch's first weight
  glm::vec2 snapped{0.0f};  // posturing: the contour point the pen is drawn to; otherwise the point itself
};

// The band's width at a contour point: the part's radius there is 7 / (3 |grad F|) (on a long
// edge of weight s the field falls at 7 / (3 s) a pixel where it crosses 1), at most the
// shape's largest weight.
double posturing_band(const SkeletonField& shape, glm::dvec2 on_contour);

// `contour` (may be null) measures the distance from points beyond the field's reach, next to
// parts thinner than the band.
OperatorChoice choose_operator(const SkeletonField& shape, const Contour* contour, glm::vec2 p);

}  // namespace sks::contour
