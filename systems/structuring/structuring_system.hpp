#pragma once
// Structuring strokes: a pen or left-mouse stroke that starts inside the shape, farther than the
// snapping distance from the contour (stroke_operator.hpp), grows a branch along its path; the
// skeleton (and so the contour) follows live, and the branch joins the skeleton when the stroke
// ends. A stroke that starts outside the shape carves instead (material removal,
// systems/structuring/carving.hpp), with the same capture. Strokes that start on or near the contour
// are posturing's (systems/posture).

#include "engine/ecs/world.hpp"

namespace sks::systems {

void apply_structuring(ecs::World& world);

}  // namespace sks::systems
