#pragma once
// The contour studio session: its components, its initial shape and its systems in order.

#include <cstdint>

#include "engine/sim/simulation.hpp"

namespace sks::game {

// A new document: the initial oval. `seed` seeds the World's PRNG.
Simulation make_studio_simulation(std::uint64_t seed = 0);

}  // namespace sks::game
