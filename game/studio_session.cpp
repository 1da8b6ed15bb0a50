#include "game/studio_session.hpp"

#include "components/contour.hpp"
#include "components/pointer.hpp"
#include "components/skeleton.hpp"
#include "components/skeleton_history.hpp"
#include "components/structuring_gesture.hpp"
#include "systems/contour/contour_system.hpp"
#include "systems/contour/initial_shape.hpp"
#include "systems/contour/structuring_system.hpp"
#include "systems/contour/studio_history_system.hpp"
#include "systems/pointer/pointer_system.hpp"

namespace sks::game {

Simulation make_studio_simulation(std::uint64_t seed) {
  Simulation simulation(
      {
          {"pointer", systems::update_pointer},
          {"history", systems::apply_studio_history},
          {"structuring", systems::apply_structuring},
          {"contour", systems::update_contour},
      },
      seed);
  ecs::World& world = simulation.world();
  world.register_component<PointerState>();
  world.register_component<KeyboardState>();
  world.register_component<Skeleton>();
  world.register_component<Contour>();
  world.register_component<StructuringGesture>();
  world.register_component<SkeletonHistory>();
  world.singleton<Skeleton>() = contour::initial_skeleton();
  world.singleton<StructuringGesture>();
  return simulation;
}

}  // namespace sks::game
