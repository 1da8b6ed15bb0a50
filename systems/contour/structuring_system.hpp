#pragma once
// Structuring strokes: a pen or left-mouse stroke that starts inside the shape, farther than the
// snapping distance from the contour, grows a branch along its path; the skeleton (and so the
// contour) follows live, and the branch joins the skeleton when the stroke ends. Strokes that
// start on or near the contour (posturing) or outside it (material removal) belong to the
// operators of issue 4 and change nothing here.

#include "engine/ecs/world.hpp"

namespace sks::systems {

// Within this distance of the contour a stroke grabs the contour (posturing), canvas pixels.
inline constexpr double contour_snapping_distance = 6.0;

void apply_structuring(ecs::World& world);

}  // namespace sks::systems
