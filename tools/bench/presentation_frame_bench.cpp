#include <benchmark/benchmark.h>

#include <filesystem>

#include "engine/input/event.hpp"
#include "engine/input/quantize.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/presentation/presentation_session.hpp"
#include "systems/render/presentation_view.hpp"

namespace sks::bench {
namespace {

const std::filesystem::path demo_site_path = std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf";

// Opening the demo site: the glTF read and checked, the buildings' frames and first shapes, the
// first id buffer; everything before the first frame but the GL upload.
void BM_LoadDemoSite(benchmark::State& state) {
  const std::string gestures = game::presentation_gesture_set_text();
  for (auto _ : state) {
    Simulation s = game::make_presentation_simulation(0, game::load_presentation_scene(demo_site_path), gestures);
    benchmark::DoNotOptimize(s.world().state_hash().combined);
  }
}
BENCHMARK(BM_LoadDemoSite)->Unit(benchmark::kMillisecond);

// The CPU time of one live frame on the calling thread: a tick during a gesture and the frame's
// draw submission (site, stroke overlay, HUD) at 1280x720, without waiting for the rasteriser.
// Under llvmpipe the submission includes vertex shading and binning, which a GPU does itself, so
// this is an upper bound of what the presenter's machine spends per frame.
void BM_PresentationFrameCpu(benchmark::State& state) {
  platform::HeadlessContext context({1280, 720});
  context.make_current();
  render::PresentationView view(context.gl());
  Simulation s = game::make_presentation_simulation(0, game::load_presentation_scene(demo_site_path), game::presentation_gesture_set_text());
  view.draw(s.world(), 1280, 720, 1.0);  // uploads and the first shadow map
  context.gl().Finish();
  std::uint32_t sample = 0;
  for (auto _ : state) {
    input::InputEvent e;
    e.kind = sample == 0 ? input::EventKind::pen_down : sample == 59 ? input::EventKind::pen_up : input::EventKind::pen_move;
    e.tick = s.next_tick();
    e.x = input::quantize_position(400.0 + 4.0 * sample);
    e.y = input::quantize_position(500.0 - 3.0 * sample);
    e.pressure = input::quantize_pressure(0.8);
    view.before_tick(s.world());
    s.step(std::span<const input::InputEvent>(&e, 1));
    view.draw(s.world(), 1280, 720, 0.5);
    state.PauseTiming();
    context.gl().Finish();
    state.ResumeTiming();
    sample = (sample + 1) % 60;
  }
  state.SetLabel("tick + draw submission, 1280x720, shadow map cached");
}
BENCHMARK(BM_PresentationFrameCpu)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench
