#pragma once
// The presentation's state machine and gesture dispatch (docs/presentation.md). Each finished
// stroke is taken once, in drawing order, with the gesture recognised on it, where it lies against
// the buildings on screen (the id buffer: picking through the deformed geometry), and the state:
//   a tap on a building selects it, a tap on nothing deselects; a loop (circle) around a building
//   selects it; the chevrons walk to the next or previous viewpoint;
//   with a building selected: up / down stretch and shrink it, left / right bend it, circles twist
//   it; in inflation mode (I) a stroke from inside across its outline inflates it there, one from
//   outside deflates it;
//   a rejected stroke changes nothing and says so.
// A deformation becomes an OperatorCommand entity; apply_operator_commands applies it. Keys:
// Escape deselects, I toggles inflation mode, L starts or stops the automatic layout,
// Ctrl+Z / Ctrl+Shift+Z undo and redo operators.
// A stroke is destroyed once taken: a gesture disappears when it has done its work.

#include <cstdint>
#include <string>

#include "engine/ecs/world.hpp"

namespace sks::systems {

// A stroke shorter than this (path length, canvas pixels) is a tap.
inline constexpr double tap_length = 12.0;

void dispatch_gestures(ecs::World& world);

void apply_operator_commands(ecs::World& world);

// The HUD's line: the state, the selected building, the viewpoint, and the last result until the
// next stroke starts or feedback_shown_ticks have passed.
inline constexpr std::uint32_t feedback_shown_ticks = 4 * 60;
std::string presentation_hud_line(const ecs::World& world);

}  // namespace sks::systems
