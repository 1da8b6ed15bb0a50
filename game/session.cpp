#include "game/session.hpp"

#include "components/edit_history.hpp"
#include "components/pointer.hpp"
#include "components/stroke.hpp"
#include "systems/history/history_system.hpp"
#include "systems/pointer/pointer_system.hpp"
#include "systems/strokes/stroke_capture_system.hpp"

namespace sks::game {

Simulation make_drawing_simulation(std::uint64_t seed) {
  Simulation simulation(
      {
          {"pointer", systems::update_pointer},
          {"history", systems::apply_history_keys},
          {"strokes", systems::capture_strokes},
      },
      seed);
  ecs::World& world = simulation.world();
  // Every pool exists from tick 0, so each tick's hash has the same parts.
  world.register_component<PointerState>();
  world.register_component<KeyboardState>();
  world.register_component<Stroke>();
  world.register_component<EditHistory>();
  world.register_component<StrokeCapture>();
  return simulation;
}

}  // namespace sks::game
