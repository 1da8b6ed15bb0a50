#pragma once
// A building's bend as the layout's lean vector and back: lean = angle * (cos d, -sin d) in world
// (x, z), for a bend of `angle` radians toward compass direction d (anticlockwise from +x seen from
// above, 90 degrees toward -z: components/building.hpp).

#include <glm/vec2.hpp>

#include "components/building.hpp"

namespace sks::layout {

glm::dvec2 lean_of(const BuildingDeformation& deformation);

// `deformation` with its bend set to `lean` and its stretch to `stretch`; its twist and bumps
// stay. A lean of (almost) nothing keeps the old direction, so the shape system turns nothing.
BuildingDeformation with_lean(const BuildingDeformation& deformation, const glm::dvec2& lean, double stretch);

}  // namespace sks::layout
