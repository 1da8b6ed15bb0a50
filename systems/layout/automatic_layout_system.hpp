#pragma once
// The automatic occlusion-reducing layout (seed 001 §6.2; docs/automatic-layout.md) as a system:
// while the AutomaticLayout singleton is running, each tick measures who hides whom from the
// presentation camera, smooths it, pushes the buildings' bodies (systems/layout/layout_forces.hpp),
// steps them (layout_integrator.hpp) and writes their leans and stretches into the Buildings'
// target deformations, which the shape system then animates. It stops by itself once settled or
// at the tick cap, reporting the occlusion before and after; after that it writes nothing more.
//
// The presentation's keys start and stop it through a LayoutRequest (components/layout_request.hpp),
// which the system takes first thing in its tick; nothing here reads keys or gestures.

#include "engine/ecs/world.hpp"

namespace sks::systems {

// What a LayoutRequest does, for the system and for tests that drive the layout directly.
// Rest state: every building's target deformation now. Starting again starts over from there.
void start_automatic_layout(ecs::World& world);
// Leaves the targets where the layout had them and reports; nothing when it is not running.
void stop_automatic_layout(ecs::World& world);

void run_automatic_layout(ecs::World& world);

}  // namespace sks::systems
