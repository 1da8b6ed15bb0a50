#pragma once
// The drawing session: which components exist and the fixed order of its systems.

#include <cstdint>

#include "engine/sim/simulation.hpp"

namespace sks::game {

inline constexpr std::uint32_t tick_rate = 60;

// The journal header's mode for drawing sessions (and for scripts, which are drawing sessions).
inline constexpr const char* drawing_mode = "draw";

Simulation make_drawing_simulation(std::uint64_t seed = 0);

}  // namespace sks::game
