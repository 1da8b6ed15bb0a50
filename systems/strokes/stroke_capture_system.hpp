#pragma once
// Turns pen and mouse drags into Stroke entities, and eraser drags into hidden strokes. A finished
// stroke or erase becomes one undoable edit.

#include <cstdint>

#include "engine/ecs/world.hpp"

namespace sks::systems {

// Samples closer than this to the last kept one add nothing visible.
inline constexpr float min_sample_spacing = 0.5f;
// Reach of the eraser around the pen tip, in canvas pixels.
inline constexpr float eraser_radius = 10.0f;

void capture_strokes(ecs::World& world);

// A count of work, for tests that check a long session costs no more as it goes on: the strokes
// whose points the eraser has looked at, since the program started (the same in every replay).
std::uint64_t strokes_the_eraser_looked_at();

}  // namespace sks::systems
