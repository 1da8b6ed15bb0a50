#pragma once
// Structuring strokes: a pen or left-mouse stroke that starts inside the shape, farther than the
// snapping distance from the contour (stroke_operator.hpp), grows a branch along its path; the
// skeleton (and so the contour) follows live, and the branch joins the skeleton when the stroke
// ends. Strokes that start on or near the contour (posturing) or outside it (material removal)
// belong to the operators of issue 4 and change nothing here.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void apply_structuring(ecs::World& world);

}  // namespace sks::systems
