#pragma once
// Toggles the studio's overlays: D the skeleton (edges by rank, node discs, weights), W the
// curvature extrema and codon word. Plain keys, no modifier: Ctrl+S and Ctrl+Z keep theirs.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void toggle_studio_view(ecs::World& world);

}  // namespace sks::systems
