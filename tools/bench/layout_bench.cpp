#include <benchmark/benchmark.h>

#include <filesystem>

#include "components/automatic_layout.hpp"
#include "game/presentation/presentation_session.hpp"
#include "systems/layout/automatic_layout_system.hpp"
#include "systems/presentation/occlusion.hpp"

namespace sks::bench {
namespace {

Simulation demo_site() {
  return game::make_presentation_simulation(
      0, game::load_presentation_scene(std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf"), "");
}

// The occlusion measure alone on the demo site from its first viewpoint: the id buffer (320x180)
// with every building's coverage kept, and the pairwise shares.
void BM_OcclusionMeasure(benchmark::State& state) {
  Simulation s = demo_site();
  for (auto _ : state) {
    const presentation::OcclusionMeasure m = presentation::measure_occlusion(s.world());
    benchmark::DoNotOptimize(m.pairwise.data());
  }
}
BENCHMARK(BM_OcclusionMeasure)->Unit(benchmark::kMillisecond);

// One layout tick (measure, forces, step, targets), its first tick after the start each time:
// the state is put back between iterations, outside the timing.
void BM_LayoutTick(benchmark::State& state) {
  Simulation s = demo_site();
  systems::start_automatic_layout(s.world());
  const AutomaticLayout started = *s.world().read_singleton<AutomaticLayout>();
  for (auto _ : state) {
    systems::run_automatic_layout(s.world());
    state.PauseTiming();
    s.world().singleton<AutomaticLayout>() = started;
    state.ResumeTiming();
  }
}
BENCHMARK(BM_LayoutTick)->Unit(benchmark::kMillisecond);

// A whole presentation tick while the layout runs, with the shape system re-deforming the
// buildings that move: 60 ticks into the layout, every iteration a fresh tick of it.
void BM_PresentationTickDuringLayout(benchmark::State& state) {
  Simulation s = demo_site();
  systems::start_automatic_layout(s.world());
  for (int t = 0; t < 60; ++t) s.step({});
  for (auto _ : state) {
    if (!s.world().read_singleton<AutomaticLayout>()->running()) {
      state.PauseTiming();
      systems::start_automatic_layout(s.world());
      state.ResumeTiming();
    }
    s.step({});
  }
}
BENCHMARK(BM_PresentationTickDuringLayout)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench
