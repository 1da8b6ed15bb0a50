#include "systems/layout/layout_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/core/portable_math.hpp"
#include "systems/layout/layout_parameters.hpp"

namespace sks::layout {

namespace {

double length(const glm::dvec2& v) { return std::sqrt(v.x * v.x + v.y * v.y); }

// Keeps the lean within `bound`; at the bound, the outward parts of the force and the velocity go.
void bound_lean(glm::dvec2& lean, glm::dvec2& velocity, glm::dvec2& force, double bound) {
  const double l = length(lean);
  if (l <= bound) return;
  const glm::dvec2 out = lean / l;
  lean = out * bound;
  const double v = velocity.x * out.x + velocity.y * out.y, f = force.x * out.x + force.y * out.y;
  if (v > 0.0) velocity -= out * v;
  if (f > 0.0) force -= out * f;
}

void bound_stretch(double& stretch, double& velocity, double& force, double low, double high) {
  if (stretch < low) {
    stretch = low;
    velocity = std::max(velocity, 0.0);
    force = std::max(force, 0.0);
  } else if (stretch > high) {
    stretch = high;
    velocity = std::min(velocity, 0.0);
    force = std::min(force, 0.0);
  }
}

}  // namespace

StepMotion step_bodies(std::span<LayoutBody> bodies, std::span<const BodyForce> forces) {
  if (forces.size() != bodies.size()) throw std::logic_error("step_bodies: one force per body");
  StepMotion motion;
  const double max_bend = max_bend_deg * pi / 180.0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    LayoutBody& b = bodies[i];
    glm::dvec2 lean_force = forces[i].lean + (b.rest_lean - b.lean) * resistance;
    double stretch_force = forces[i].stretch + (b.rest_stretch - b.stretch) * resistance;
    const glm::dvec2 lean_before = b.lean_velocity;
    const double stretch_before = b.stretch_velocity;
    // v' = v + dt (F - c v'): the damping taken at the new velocity.
    const double keep = 1.0 / (1.0 + tick_seconds * damping * b.damping_boost);
    b.lean_velocity = (b.lean_velocity + lean_force * tick_seconds) * keep;
    b.stretch_velocity = (b.stretch_velocity + stretch_force * tick_seconds) * keep;
    const bool swung = lean_before.x * b.lean_velocity.x + lean_before.y * b.lean_velocity.y < 0.0 || stretch_before * b.stretch_velocity < 0.0;
    b.damping_boost = swung ? std::min(max_damping_boost, b.damping_boost * swing_boost) : std::max(1.0, b.damping_boost * swing_relax);
    b.lean += b.lean_velocity * tick_seconds;
    b.stretch += b.stretch_velocity * tick_seconds;
    bound_lean(b.lean, b.lean_velocity, lean_force, std::max(max_bend, length(b.rest_lean)));
    bound_stretch(b.stretch, b.stretch_velocity, stretch_force, std::min(min_stretch, b.rest_stretch), std::max(max_stretch, b.rest_stretch));
    motion.max_force = std::max({motion.max_force, length(lean_force), std::fabs(stretch_force)});
    motion.max_speed = std::max({motion.max_speed, length(b.lean_velocity), std::fabs(b.stretch_velocity)});
  }
  return motion;
}

bool settle(std::uint32_t& calm_ticks, const StepMotion& motion) {
  if (motion.max_force < calm_force && motion.max_speed < calm_speed) {
    ++calm_ticks;
  } else if (motion.max_force > unrest_factor * calm_force || motion.max_speed > unrest_factor * calm_speed) {
    calm_ticks = 0;
  }
  return calm_ticks >= calm_needed;
}

}  // namespace sks::layout
