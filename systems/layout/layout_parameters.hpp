#pragma once
// The automatic layout's constants (docs/automatic-layout.md). Every body has unit mass; time is
// in seconds, one tick is 1/60 s. Lean in radians, stretch as a height factor.

#include <cstdint>

namespace sks::layout {

inline constexpr double tick_seconds = 1.0 / 60.0;

// Resistance toward the rest state: omega = 3 /s, so dt * omega = 0.05, far inside the 2 that
// semi-implicit Euler needs, and a settling time near 5 / omega = 1.7 s.
inline constexpr double resistance = 9.0;
// Critical damping of the resistance alone, 2 sqrt(k m): no overshoot to ring down.
inline constexpr double damping = 6.0;
// But the occlusion forces add a stiffness of their own, far larger for a building near the
// camera (a degree of lean sweeps many pixels), and they act through the shape system's easing,
// about 12 ticks late: such a body would swing about its balance for ever. So each time a body's
// velocity turns back, its damping doubles (up to 16 times); it relaxes by 3% a tick otherwise.
// The damping is applied implicitly, stable at any boost.
inline constexpr double swing_boost = 2.0;
inline constexpr double swing_relax = 0.97;
inline constexpr double max_damping_boost = 16.0;

// Bend force per unit of importance-weighted occlusion, (I_j / mean I) O(i, j): hiding a third of
// a building of 1.5 x the mean importance pushes as hard as the resistance of 38 degrees, so such
// an occluder leans until it hides less or meets the bound.
inline constexpr double bend_gain = 10.0;
// Stretch forces per unit of (I_i - mean I) / mean I: important buildings grow a little, and
// unimportant ones shrink as far as they hide more important ones, fully from this much weighted
// occlusion up.
inline constexpr double grow_gain = 0.8;
inline constexpr double shrink_gain = 6.0;
inline constexpr double shrink_full_occlusion = 0.2;

// Bounds (widened to the rest state where the presenter went further by hand).
inline constexpr double max_bend_deg = 35.0;
inline constexpr double min_stretch = 0.5;
inline constexpr double max_stretch = 1.5;

// Each tick the smoothed occlusion closes this share of its gap to the measured one (a time
// constant of about 3 ticks): pixel-sized steps of the measure no longer flip the forces.
inline constexpr double occlusion_smoothing = 0.3;

// Convergence: calm while the largest static force (rad/s^2 or 1/s^2) and speed (rad/s or 1/s)
// are under these; a tick over twice either starts the count again, one in between only holds it
// (hysteresis: noise at the threshold neither converges nor resets). Settled after calm_needed
// calm ticks; never more than tick_cap ticks in all.
inline constexpr double calm_force = 0.03;
inline constexpr double calm_speed = 0.005;
inline constexpr double unrest_factor = 2.0;
inline constexpr std::uint32_t calm_needed = 30;
inline constexpr std::uint32_t tick_cap = 900;

}  // namespace sks::layout
