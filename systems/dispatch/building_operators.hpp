#pragma once
// What each presentation gesture does to a building's deformation (seed 001, the thesis'
// operators), as pure functions of the deformation before, the stroke's size on screen against
// the building's, and the camera's right direction on the ground. Amounts follow the stroke: a
// stroke as long as the building is tall doubles its height, bends it by 45 degrees, and so on.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "components/building.hpp"

namespace sks::dispatch {

inline constexpr double max_bend_deg = 60.0;
inline constexpr double max_twist_deg = 180.0;
inline constexpr double bend_per_height_deg = 45.0;   // a stroke as long as the building is tall
inline constexpr double twist_per_width_deg = 90.0;   // a circle as wide as the building
inline constexpr double bump_extent = 0.15;           // share of the height either side of the stroke
inline constexpr double max_inflation = 1.0;          // a bump at most doubles the width
inline constexpr double max_deflation = -0.9;

// Up: taller by the stroke's height over the building's (on screen); down: shorter by it.
BuildingDeformation stretch(const BuildingDeformation& d, double stroke_height, double building_height, bool up);

// Toward the camera's right (or left): the lean adds as a vector on the ground, so a bend to the
// left after one to the right straightens the building first. `camera_right` is horizontal-ish.
BuildingDeformation bend(const BuildingDeformation& d, double stroke_width, double building_height, const glm::dvec3& camera_right,
                         bool toward_right);

// A clockwise circle on screen twists clockwise seen from above (the camera looks down on the site).
BuildingDeformation twist(const BuildingDeformation& d, double circle_size, double building_width, bool clockwise);

// A bump at `level` (0 base to 1 top); inflating when the stroke left the building, deflating when
// it entered it; `reach` is how far beyond the outline the stroke went, over the building's width.
// A bump within half an extent of one already there adds to it, and so does any bump once the
// building has max_deformation_bumps (into the nearest): however many strokes a talk has, the
// building keeps what a scene file can hold. A bump that comes to nothing is removed.
BuildingDeformation bump(const BuildingDeformation& d, double level, double reach, bool inflate);

}  // namespace sks::dispatch
