#include "game/draw/drawing_session.hpp"

#include "components/edit_history.hpp"
#include "game/session_parts.hpp"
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
  register_pointer_components(world);
  register_stroke_components(world);
  world.register_component<EditHistory>();
  return simulation;
}

}  // namespace sks::game
