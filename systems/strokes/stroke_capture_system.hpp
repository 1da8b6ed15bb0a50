#pragma once
// Turns pen and mouse drags into Stroke entities, and eraser drags into hidden strokes. A finished
// stroke or erase becomes one undoable edit.

#include "engine/ecs/world.hpp"

namespace sks::systems {

// Samples closer than this to the last kept one add nothing visible.
inline constexpr float min_sample_spacing = 0.5f;
// Reach of the eraser around the pen tip, in canvas pixels.
inline constexpr float eraser_radius = 10.0f;

void capture_strokes(ecs::World& world);

}  // namespace sks::systems
