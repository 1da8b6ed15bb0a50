#include "systems/layout/automatic_layout_system.hpp"

#include <cmath>
#include <vector>

#include "components/automatic_layout.hpp"
#include "components/building.hpp"
#include "components/layout_request.hpp"
#include "components/presentation_camera.hpp"
#include "engine/ecs/take_all.hpp"
#include "systems/layout/bend_lean.hpp"
#include "systems/layout/layout_integrator.hpp"
#include "systems/layout/layout_parameters.hpp"
#include "systems/presentation/occlusion.hpp"
#include "systems/presentation/screen_projection.hpp"

namespace sks::systems {

namespace {

// The camera's right in the ground plane, world (x, z): leaning that way moves a top to the right
// of the screen. Straight down with a roll of 90 degrees it has none; +x then.
glm::dvec2 ground_right(const ecs::World& world) {
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  if (camera == nullptr) return {1.0, 0.0};
  const glm::dvec3 r = presentation::ScreenProjection(*camera).right();
  const double l = std::sqrt(r.x * r.x + r.z * r.z);
  return l > 1e-6 ? glm::dvec2(r.x / l, r.z / l) : glm::dvec2(1.0, 0.0);
}

// The measure in the bodies' order (a building that has gone since the start counts as hidden by
// no one and on the screen nowhere).
struct BodyMeasure {
  std::vector<double> occlusion;  // bodies x bodies
  std::vector<glm::dvec2> centroids;
};

BodyMeasure in_body_order(const presentation::OcclusionMeasure& m, const std::vector<LayoutBody>& bodies) {
  const std::size_t n = bodies.size();
  std::vector<std::size_t> at(n, m.buildings.size());
  for (std::size_t b = 0; b < n; ++b)
    for (std::size_t k = 0; k < m.buildings.size(); ++k)
      if (m.buildings[k].entity == bodies[b].entity) at[b] = k;
  BodyMeasure out{std::vector<double>(n * n, 0.0), std::vector<glm::dvec2>(n, glm::dvec2(0.0))};
  for (std::size_t i = 0; i < n; ++i) {
    if (at[i] == m.buildings.size()) continue;
    out.centroids[i] = m.buildings[at[i]].centroid;
    for (std::size_t j = 0; j < n; ++j)
      if (at[j] != m.buildings.size()) out.occlusion[i * n + j] = m.occlusion(at[i], at[j]);
  }
  return out;
}

void finish(ecs::World& world, AutomaticLayout& layout, LayoutPhase phase) {
  const presentation::OcclusionMeasure m = presentation::measure_occlusion(world);
  layout.phase = phase;
  layout.report.hidden_after = presentation::weighted_hidden(m);
  layout.report.important_hidden_after = presentation::important_weighted_hidden(m);
  layout.report.ticks = layout.tick;
}

// Every request is taken, in the order asked: a start and a stop in one tick end stopped.
void take_layout_requests(ecs::World& world) {
  for (const auto& [asker, request] : ecs::take_all<LayoutRequest>(world)) {
    if (request.action == LayoutAction::start) start_automatic_layout(world);
    else stop_automatic_layout(world);
  }
}

}  // namespace

void start_automatic_layout(ecs::World& world) {
  const presentation::OcclusionMeasure m = presentation::measure_occlusion(world);
  AutomaticLayout& layout = world.singleton<AutomaticLayout>();
  layout = AutomaticLayout{};
  layout.phase = LayoutPhase::running;
  for (const presentation::BuildingOcclusion& b : m.buildings) {
    const BuildingDeformation& d = world.read<Building>(b.entity).deformation;
    const glm::dvec2 lean = layout::lean_of(d);
    layout.bodies.push_back({b.entity, b.importance, lean, d.stretch, lean, glm::dvec2(0.0), d.stretch, 0.0});
  }
  // Smoothing starts from the measure, not from nothing, so the first forces are already whole.
  layout.smoothed_occlusion = in_body_order(m, layout.bodies).occlusion;
  layout.sides.assign(layout.smoothed_occlusion.size(), 0);
  layout.report.hidden_before = presentation::weighted_hidden(m);
  layout.report.important_hidden_before = presentation::important_weighted_hidden(m);
}

void stop_automatic_layout(ecs::World& world) {
  const AutomaticLayout* now = world.read_singleton<AutomaticLayout>();
  if (now == nullptr || !now->running()) return;
  finish(world, world.singleton<AutomaticLayout>(), LayoutPhase::stopped);
}

void run_automatic_layout(ecs::World& world) {
  take_layout_requests(world);
  // Read first: a layout at rest is not marked changed, so its hash is not recomputed.
  const AutomaticLayout* now = world.read_singleton<AutomaticLayout>();
  if (now == nullptr || !now->running()) return;
  const BodyMeasure measured = in_body_order(presentation::measure_occlusion(world), now->bodies);
  const glm::dvec2 right = ground_right(world);
  AutomaticLayout& layout = world.singleton<AutomaticLayout>();
  for (std::size_t k = 0; k < layout.smoothed_occlusion.size(); ++k)
    layout.smoothed_occlusion[k] += (measured.occlusion[k] - layout.smoothed_occlusion[k]) * layout::occlusion_smoothing;
  const std::vector<layout::BodyForce> forces = layout::occlusion_forces(layout.bodies, layout.smoothed_occlusion, measured.centroids, right, layout.sides);
  const layout::StepMotion motion = layout::step_bodies(layout.bodies, forces);
  for (const LayoutBody& b : layout.bodies) {
    const Building* building = world.find_read<Building>(b.entity);
    if (building == nullptr) continue;
    const BuildingDeformation target = layout::with_lean(building->deformation, b.lean, b.stretch);
    if (!(target == building->deformation)) world.find<Building>(b.entity)->deformation = target;
  }
  ++layout.tick;
  if (layout::settle(layout.calm_ticks, motion)) {
    finish(world, layout, LayoutPhase::converged);
  } else if (layout.tick >= layout::tick_cap) {
    finish(world, layout, LayoutPhase::capped);
  }
}

}  // namespace sks::systems
