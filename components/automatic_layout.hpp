#pragma once
// The automatic layout's state, a singleton (seed 001 §6.2; docs/automatic-layout.md): per
// building a small mechanical body whose position is its deformation (a lean and a stretch) held
// toward the deformation it had when the layout started, the occlusion it pushes against smoothed
// over ticks, how long it has been calm, and the report of the run.

#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>

#include "components/component_ids.hpp"
#include "engine/ecs/entity.hpp"

namespace sks {

// A bend as a vector in the ground plane: world (x, z), its length the bend angle in radians and
// its direction the way the top leans; a vector, so that the layout's forces add and a bend through
// zero needs no turn of the direction.
struct LayoutBody {
  ecs::Entity entity;
  double importance = 5.0;
  glm::dvec2 rest_lean{0.0};
  double rest_stretch = 1.0;
  glm::dvec2 lean{0.0};
  glm::dvec2 lean_velocity{0.0};  // radians per second
  double stretch = 1.0;
  double stretch_velocity = 0.0;  // per second
  double damping_boost = 1.0;     // how many times the base damping this body has now: it grows when the body swings back

  static constexpr auto fields() {
    return std::make_tuple(&LayoutBody::entity, &LayoutBody::importance, &LayoutBody::rest_lean, &LayoutBody::rest_stretch,
                           &LayoutBody::lean, &LayoutBody::lean_velocity, &LayoutBody::stretch, &LayoutBody::stretch_velocity,
                           &LayoutBody::damping_boost);
  }
};

enum class LayoutPhase : std::uint8_t {
  idle,       // never started
  running,
  converged,  // settled: the targets it wrote stay as they are
  capped,     // ran into the tick cap before settling
  stopped,    // stopped from outside
};

struct LayoutReport {
  double hidden_before = 0.0;            // importance-weighted hidden share, every building
  double important_hidden_before = 0.0;  // the same over the buildings above the mean importance
  double hidden_after = 0.0;
  double important_hidden_after = 0.0;
  std::uint32_t ticks = 0;

  static constexpr auto fields() {
    return std::make_tuple(&LayoutReport::hidden_before, &LayoutReport::important_hidden_before, &LayoutReport::hidden_after,
                           &LayoutReport::important_hidden_after, &LayoutReport::ticks);
  }
};

struct AutomaticLayout {
  static constexpr std::uint16_t component_id = component_ids::automatic_layout;
  static constexpr const char* component_name = "AutomaticLayout";

  LayoutPhase phase = LayoutPhase::idle;
  std::uint32_t tick = 0;        // ticks since it started
  std::uint32_t calm_ticks = 0;  // consecutive ticks under the convergence thresholds
  std::vector<LayoutBody> bodies;          // by entity
  std::vector<double> smoothed_occlusion;  // bodies x bodies, [i * n + j]: the low-passed O(i, j)
  std::vector<std::int8_t> sides;          // bodies x bodies: which way i leans from j, +-1, 0 undecided
  LayoutReport report;

  bool running() const { return phase == LayoutPhase::running; }

  static constexpr auto fields() {
    return std::make_tuple(&AutomaticLayout::phase, &AutomaticLayout::tick, &AutomaticLayout::calm_ticks, &AutomaticLayout::bodies,
                           &AutomaticLayout::smoothed_occlusion, &AutomaticLayout::sides, &AutomaticLayout::report);
  }
};

}  // namespace sks
