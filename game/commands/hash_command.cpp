#include <cstdio>

#include "engine/core/hex.hpp"
#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/session_input.hpp"

namespace sks::game {

int run_hash(const HashOptions& options) {
  const SessionInput input = load_session_input(options.input_path, {options.max_hours});
  if (input.journal && input.journal->damage)
    std::fprintf(stderr, "warning: %s\n", journal::describe_damage(*input.journal, options.input_path).c_str());
  Simulation simulation = make_session_simulation(input);
  TrackPlayer player(simulation, input.track);
  const std::uint32_t every = options.every == 0 ? 1 : options.every;
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    const ecs::StateHash hash = simulation.world().state_hash();
    if (tick % every == 0 || tick + 1 == input.track.tick_count) std::printf("%u %s\n", tick, hex64(hash.combined).c_str());
  }
  return 0;
}

}  // namespace sks::game
