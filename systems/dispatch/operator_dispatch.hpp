#pragma once
// The presentation's gesture dispatch (docs/presentation.md). Each finished stroke is taken once,
// in drawing order, with the gesture recognised on it, where it lies against the buildings on
// screen (the id buffer: picking through the deformed geometry), and the state:
//   a tap on a building selects it, a tap on nothing deselects; a loop (circle) around a building
//   selects it; the chevrons ask the walkthrough for the next or previous viewpoint (a
//   CameraMoveRequest) and hold later strokes back until the move ends;
//   with a building selected: up / down stretch and shrink it, left / right bend it, circles twist
//   it; in inflation mode (I) a stroke from inside across its outline inflates it there, one from
//   outside deflates it;
//   a rejected stroke changes nothing and says so.
// A deformation becomes an OperatorCommand entity, which apply_operator_commands applies
// (operator_commands.hpp); the keys are presentation_keys.hpp's. A stroke is destroyed once
// taken: a gesture disappears when it has done its work.

#include "engine/ecs/world.hpp"

namespace sks::systems {

// A stroke shorter than this (path length, canvas pixels) is a tap.
inline constexpr double tap_length = 12.0;

void dispatch_gestures(ecs::World& world);

}  // namespace sks::systems
