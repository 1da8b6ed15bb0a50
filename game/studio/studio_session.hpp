#pragma once
// The contour studio session: its components, its starting shape and its systems in order.

#include <cstdint>

#include "components/skeleton.hpp"
#include "engine/ecs/world.hpp"
#include "engine/sim/simulation.hpp"
#include "systems/studio/contour_document.hpp"

namespace sks::game {

// The journal header's mode for studio sessions.
inline constexpr const char* studio_mode = "studio";

// A document whose skeleton is `start`: the initial oval for a new one. `seed` seeds the World's PRNG.
Simulation make_studio_simulation(std::uint64_t seed, const Skeleton& start);
Simulation make_studio_simulation(std::uint64_t seed = 0);

// The document as the World holds it now: its skeleton and contour.
contour::ContourDocument current_document(const ecs::World& world);

}  // namespace sks::game
