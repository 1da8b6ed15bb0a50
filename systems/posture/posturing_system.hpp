#pragma once
// Posturing strokes (seed 000 §4.3): a stroke that starts on or near the contour grabs the
// characteristic branch under it and bends it like a chain of beams clamped at its tail, its
// details following rigidly. While the pen drags, the new posture is a ghost
// (PosturingGesture::posed, GhostContour) over the unchanged shape; lifting the pen commits it as
// one undoable operation, Escape cancels it.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void apply_posturing(ecs::World& world);

}  // namespace sks::systems
