#pragma once
// Face of systems/structuring (tests/house_rules_test.cpp lists it): other capabilities may include it.
// Material removal (beyond seed 000, which lists it as future work): a stroke that starts outside
// the shape carves along its path with a branch of carving edges, whose field is subtracted from
// the shape's. Its width is inferred as structuring infers thickness: from the distance between
// where the stroke starts and the posturing band's outer edge (start just past the band for a
// fine cut), then 0.9 at each vertex.
// A carving branch stands alone: it is joined to nothing, and posturing leaves it where it was cut.

#include <glm/vec2.hpp>

#include "components/contour.hpp"
#include "components/structuring_gesture.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

// The nearest contour sample to p, and the distance to it; `found` is false without a contour.
struct ContourNearest {
  bool found = false;
  glm::vec2 point{0.0f};
  float distance = 0.0f;
};
ContourNearest nearest_on_contour(const Contour& contour, glm::vec2 p);

// The narrowest cut: a carving branch's first weight is at least this, canvas pixels.
inline constexpr float least_carving_width = 6.0f;

// The first weight of a carving branch started at p: the distance to the posturing band's outer
// edge, at least the least carving width and at most half the shape's largest weight (a cut,
// not a flood).
float carving_width(const SkeletonField& shape, const Contour& contour, glm::vec2 p);

// A carving gesture starting at p, heading for the contour; empty `anchored` without a contour.
BranchGesture begin_carving(const SkeletonField& shape, const Contour& contour, glm::vec2 p);

// d at the newest anchor of a carving branch: on along the chain (the shape's field says nothing
// about where a cut should go).
glm::vec2 carving_direction(const BranchGesture& gesture);

}  // namespace sks::contour
