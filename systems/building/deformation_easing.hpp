#pragma once
// Deformations animate toward their target: each tick the shown deformation closes a fixed share
// of its gap to the target, an exponential approach with a time constant of 0.15 s at 60 ticks per
// second, and lands exactly on the target once every parameter is near enough, so the animation
// ends and the building stops changing (and stops costing a re-deformation).
//
// Bumps pair up by their place in the list: a new bump grows from nothing at its target height, a
// bump the target no longer has shrinks to nothing where it is and is then dropped.

#include "components/building.hpp"

namespace sks::building {

inline constexpr double easing_share = 0.1052;  // 1 - exp(-1 / (0.15 s * 60 ticks/s))

// Nearer than these, a parameter lands on its target.
inline constexpr double landing_stretch = 1e-4;
inline constexpr double landing_degrees = 0.01;
inline constexpr double landing_share = 1e-4;  // bump height, extent and amount

BuildingDeformation ease_toward(const BuildingDeformation& shown, const BuildingDeformation& target);

}  // namespace sks::building
