#include "game/studio/studio_session.hpp"

#include "components/contour.hpp"
#include "components/contour_reading.hpp"
#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"
#include "components/skeleton_history.hpp"
#include "components/structuring_gesture.hpp"
#include "components/studio_view.hpp"
#include "components/tool.hpp"
#include "game/session_parts.hpp"
#include "systems/contour/contour_reading_system.hpp"
#include "systems/contour/contour_system.hpp"
#include "systems/pointer/pointer_system.hpp"
#include "systems/posture/ghost_contour_system.hpp"
#include "systems/posture/posturing_system.hpp"
#include "systems/structuring/structuring_system.hpp"
#include "systems/studio/initial_shape.hpp"
#include "systems/studio/studio_history_system.hpp"
#include "systems/studio/studio_view_system.hpp"
#include "systems/studio/tool_system.hpp"

namespace sks::game {

Simulation make_studio_simulation(std::uint64_t seed) { return make_studio_simulation(seed, contour::initial_skeleton()); }

Simulation make_studio_simulation(std::uint64_t seed, const Skeleton& start) {
  Simulation simulation(
      {
          {"pointer", systems::update_pointer},
          {"view", systems::toggle_studio_view},
          {"history", systems::apply_studio_history},
          {"structuring", systems::apply_structuring},
          {"posturing", systems::apply_posturing},
          {"tool", systems::update_tool},
          {"contour", systems::update_contour},
          {"reading", systems::read_contour_curvature},
          {"ghost", systems::update_ghost_contour},
      },
      seed);
  ecs::World& world = simulation.world();
  register_pointer_components(world);
  register_studio_components(world);
  world.register_component<ContourReading>();
  world.register_component<StudioView>();
  world.singleton<Skeleton>() = start;
  world.singleton<StructuringGesture>();
  world.singleton<StudioView>();
  world.singleton<PosturingGesture>();
  return simulation;
}

contour::ContourDocument current_document(const ecs::World& world) {
  contour::ContourDocument document;
  if (const Skeleton* skeleton = world.read_singleton<Skeleton>()) document.skeleton = *skeleton;
  if (const Contour* contour = world.read_singleton<Contour>()) document.contour = *contour;
  return document;
}

}  // namespace sks::game
