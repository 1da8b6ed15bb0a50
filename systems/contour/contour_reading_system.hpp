#pragma once
// Reads the Contour as a shape into the ContourReading singleton (components/contour_reading.hpp):
// each loop's curvature extrema (curvature_word.hpp), with the threshold that keeps the word the
// same at every zoom. It reads again only when the contour was extracted from a newer skeleton.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void read_contour_curvature(ecs::World& world);

}  // namespace sks::systems
