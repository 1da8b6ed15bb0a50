#include <benchmark/benchmark.h>

#include <string>

#include "components/building.hpp"
#include "engine/input/event.hpp"
#include "engine/input/quantize.hpp"
#include "game/presentation/presentation_session.hpp"
#include "systems/presentation/id_buffer.hpp"

namespace sks::bench {
namespace {

game::PresentationScene demo_site() {
  return game::load_presentation_scene(std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf");
}

input::InputEvent pen(input::EventKind kind, std::uint32_t tick, float x, float y) {
  input::InputEvent e;
  e.kind = kind;
  e.tick = tick;
  e.x = input::quantize_position(x);
  e.y = input::quantize_position(y);
  e.pressure = input::quantize_pressure(kind == input::EventKind::pen_up ? 0.0 : 0.8);
  e.time_us = static_cast<std::uint64_t>(tick) * 16667;
  return e;
}

// A tick of the demo site's presentation during a gesture: the pen moving (the stroke grows and
// its hint is recognised again), and one building easing into a new twist (its mesh deformed
// again). Strokes of 60 samples are drawn over and over.
void BM_PresentationTickDuringAGesture(benchmark::State& state) {
  Simulation s = game::make_presentation_simulation(0, demo_site(), game::presentation_gesture_set_text());
  ecs::Entity tower;
  s.world().view<const Building>().each([&](ecs::Entity e, const Building&) { tower = e; });
  std::uint32_t sample = 0;
  for (auto _ : state) {
    const std::uint32_t tick = s.next_tick();
    const float x = 400.0f + 4.0f * static_cast<float>(sample), y = 500.0f - 3.0f * static_cast<float>(sample);
    const input::EventKind kind = sample == 0 ? input::EventKind::pen_down : sample == 59 ? input::EventKind::pen_up : input::EventKind::pen_move;
    const input::InputEvent e = pen(kind, tick, x, y);
    if (sample == 0) s.world().find<Building>(tower)->deformation.twist_deg += 30.0;
    s.step(std::span<const input::InputEvent>(&e, 1));
    sample = (sample + 1) % 60;
  }
}
BENCHMARK(BM_PresentationTickDuringAGesture)->Unit(benchmark::kMicrosecond);

// The id buffer of the demo site from the first viewpoint: what a tap or a loop costs to pick.
void BM_IdBufferOfTheDemoSite(benchmark::State& state) {
  Simulation s = game::make_presentation_simulation(0, demo_site(), "");
  for (auto _ : state) benchmark::DoNotOptimize(presentation::IdBuffer(s.world()));
}
BENCHMARK(BM_IdBufferOfTheDemoSite)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sks::bench
