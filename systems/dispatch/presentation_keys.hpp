#pragma once
// The presentation's keys (docs/presentation.md): Escape deselects, I toggles inflation mode on the
// selected building, L asks the automatic layout to start or stop, Ctrl+Z / Ctrl+Shift+Z (or
// Ctrl+Y) undo and redo operators, B enters the design mode (design_mode.hpp), where B raises the
// footprint, Escape leaves and undo is the studio's. The walkthrough's keys are the camera's (walkthrough.hpp).

#include "engine/ecs/world.hpp"

namespace sks::systems {

void apply_presentation_keys(ecs::World& world);

}  // namespace sks::systems
