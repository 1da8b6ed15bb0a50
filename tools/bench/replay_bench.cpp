#include <benchmark/benchmark.h>

#include <string>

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

// An hour of real drawing as a script: rows of short strokes over the canvas, every eighth rubbed
// out by the eraser, an undo and a redo after every fiftieth; the drawing piles up as it does on a
// page, about 6,500 strokes over the hour.
input::InputTrack hour_of_drawing_with_eraser() {
  std::string script;
  auto at = [&](std::uint32_t tick, const std::string& what) { script += "at " + std::to_string(tick) + " " + what + "\n"; };
  std::uint32_t tick = 1;
  for (int k = 0; tick < 216000 - 48; ++k) {
    const int x = 30 + (k % 40) * 30, y = 40 + ((k / 40) % 12) * 55;
    at(tick++, "pen down " + std::to_string(x) + " " + std::to_string(y) + " pressure 0.7");
    for (int i = 1; i < 30; ++i) at(tick++, "pen move " + std::to_string(x + i % 5) + " " + std::to_string(y + i + i / 2) + " pressure 0.7");
    at(tick, "pen up " + std::to_string(x + 4) + " " + std::to_string(y + 45));
    tick += 2;
    if (k % 8 == 7) {
      for (int i = 0; i <= 6; ++i)
        at(tick++, std::string(i == 0 ? "pen down " : i == 6 ? "pen up " : "pen move ") + std::to_string(x - 8 + 3 * i) + " " +
                       std::to_string(y + 20) + " eraser");
      ++tick;
    }
    if (k % 50 == 49) {
      at(tick++, "key down z ctrl");
      at(tick++, "key up z ctrl");
      at(tick++, "key down z ctrl shift");
      at(tick++, "key up z ctrl shift");
    }
  }
  return input::parse_script(script, "an hour of drawing", 60);
}

// What `verify` of an hour of drawing with the eraser costs on one core (issue 23: at most 3 s).
void BM_ReplayHourOfDrawingWithEraser(benchmark::State& state) {
  static const input::InputTrack track = hour_of_drawing_with_eraser();
  replay(state, track);
}
BENCHMARK(BM_ReplayHourOfDrawingWithEraser)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_ReplayDemoScript(benchmark::State& state) {
  replay(state, input::load_script(SKETCHSTAGE_SOURCE_DIR "/assets/scripts/demo.txt"));
}
BENCHMARK(BM_ReplayDemoScript)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench
