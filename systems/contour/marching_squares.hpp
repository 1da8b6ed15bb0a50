#pragma once
// Coarse marching squares over the field: the topology of the iso-line F = 1 and a first
// polyline per loop, oriented with the inside on the left of the walking direction (x right,
// y down taken as plain axes: outer loops have positive signed area, holes negative).
// Saddle cells are resolved by the field at the cell centre.

#include <vector>

#include <glm/vec2.hpp>

#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

// `cell` is the grid spacing in pixels; it must be at most half the smallest weight, or thin
// parts are missed. Loops come in scan order of their first crossing, each starting there.
// By default only the band around the iso-line is evaluated at full resolution;
// `evaluate_every_node` evaluates them all (the reference the tests compare with).
std::vector<std::vector<glm::dvec2>> march_squares(const SkeletonField& field, double cell,
                                                   bool evaluate_every_node = false);

}  // namespace sks::contour
