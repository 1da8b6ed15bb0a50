#pragma once
// Runs the drawing systems on a script, tick by tick, without the game layer.

#include <string>

#include "components/edit_history.hpp"
#include "components/pointer.hpp"
#include "components/stroke.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/input/script.hpp"
#include "engine/sim/simulation.hpp"
#include "systems/history/history_system.hpp"
#include "systems/pointer/pointer_system.hpp"
#include "systems/strokes/stroke_capture_system.hpp"

namespace sks::test {

inline Simulation drawing_systems() {
  return Simulation({{"pointer", systems::update_pointer},
                     {"history", systems::apply_history_keys},
                     {"strokes", systems::capture_strokes}},
                    0);
}

inline void run_script(Simulation& sim, const std::string& script) {
  const input::InputTrack track = input::parse_script(script, "test script");
  TrackPlayer player(sim, track);
  while (!player.finished()) player.step();
}

inline std::vector<const Stroke*> visible_strokes(ecs::World& w) {
  std::vector<const Stroke*> out;
  w.view<const Stroke>().each([&](const Stroke& s) {
    if (!s.hidden) out.push_back(&s);
  });
  return out;
}

}  // namespace sks::test
