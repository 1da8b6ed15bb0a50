#pragma once
// One step of the layout's bodies (docs/automatic-layout.md): semi-implicit Euler, the velocity
// first from the force at the current position (damping taken at the new velocity), then the
// position from the new velocity,
//   v' = v + dt (F + k_r (q0 - q) - c b v'),  q' = q + dt v',
// where b, the body's damping boost, doubles each time its velocity turns back (layout_parameters.hpp);
// with the bend kept under its bound and the stretch within its range (what pushes past a bound
// is dropped, force and velocity both); and the convergence rule, with hysteresis.

#include <cstdint>
#include <span>

#include "components/automatic_layout.hpp"
#include "systems/layout/layout_forces.hpp"

namespace sks::layout {

struct StepMotion {
  double max_force = 0.0;  // the largest static force (occlusion plus resistance, no damping), after the bounds
  double max_speed = 0.0;  // the largest speed after the step
};

StepMotion step_bodies(std::span<LayoutBody> bodies, std::span<const BodyForce> forces);

// Counts calm ticks (both under their thresholds), restarts the count on a tick over twice
// either, holds it in between. True once the count reaches calm_needed.
bool settle(std::uint32_t& calm_ticks, const StepMotion& motion);

}  // namespace sks::layout
