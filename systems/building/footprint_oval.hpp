#pragma once
// A new footprint's first shape: the contour studio's oval (systems/studio/initial_shape.hpp),
// one skeleton segment along x whose two nodes have one radius, sized so that its contour, not
// its skeleton, spans a given length and width. The field's iso-line lies inside the nodes'
// radius, by how much depends on the kernel, so the radius and the segment are solved for on the
// field itself (bisection), not from a constant.

#include <glm/vec2.hpp>

#include "components/skeleton.hpp"

namespace sks::building {

// The oval around `at` whose contour spans `length` along x and `width` along y (canvas pixels).
Skeleton oval_spanning(glm::dvec2 at, double length, double width);

}  // namespace sks::building
