#include <benchmark/benchmark.h>

#include "engine/sim/track_player.hpp"
#include "engine/input/script.hpp"
#include "game/draw/drawing_session.hpp"
#include "tests/support/synthetic_pen_session.hpp"

namespace sks::bench {
namespace {

input::InputTrack pen_track(std::uint32_t ticks) {
  input::InputTrack track;
  for (const auto& tick_events : test::synthetic_pen_session(ticks, 266.0))
    track.events.insert(track.events.end(), tick_events.begin(), tick_events.end());
  track.tick_count = ticks;
  return track;
}

// Headless replay without rendering, hashing every tick as verify does: ticks per second.
void replay(benchmark::State& state, const input::InputTrack& track) {
  for (auto _ : state) {
    Simulation sim = game::make_drawing_simulation(0);
    TrackPlayer player(sim, track);
    while (!player.finished()) {
      player.step();
      benchmark::DoNotOptimize(sim.world().state_hash().combined);
    }
  }
  state.SetItemsProcessed(state.iterations() * track.tick_count);
  state.SetLabel("items = ticks");
}

void BM_ReplayTenMinutesOfPenStrokes(benchmark::State& state) { replay(state, pen_track(10 * 60 * 60)); }
BENCHMARK(BM_ReplayTenMinutesOfPenStrokes)->Unit(benchmark::kMillisecond);

void BM_ReplayDemoScript(benchmark::State& state) {
  replay(state, input::load_script(SKETCHSTAGE_SOURCE_DIR "/assets/scripts/demo.txt"));
}
BENCHMARK(BM_ReplayDemoScript)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench
