#pragma once
// The drawing session: which components exist and the fixed order of its systems.

#include <cstdint>

#include "engine/sim/simulation.hpp"

namespace sks::game {

inline constexpr std::uint32_t tick_rate = 60;

Simulation make_drawing_simulation(std::uint64_t seed = 0);

}  // namespace sks::game
