#include <cstdio>

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "engine/core/hex.hpp"
#include "engine/input/script.hpp"
#include "engine/platform/headless_context.hpp"
#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/frame_writer.hpp"
#include "game/progress_bar.hpp"
#include "game/session.hpp"
#include "game/studio_session.hpp"
#include "systems/contour/contour_document.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {

int run_studio(const StudioOptions& options) {
  const input::InputTrack track = input::load_script(options.script_path, tick_rate);
  Simulation simulation = make_studio_simulation(0);
  TrackPlayer player(simulation, track);
  FrameWriter frames(options.frames_dir, options.every);
  std::optional<platform::HeadlessContext> context;
  std::optional<render::StrokeRenderer> renderer;
  if (options.frames_dir) {
    context.emplace(platform::HeadlessOptions{options.width, options.height});
    renderer.emplace(context->gl());
  }
  ProgressBar progress("studio");
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    if (frames.wants(tick, player.tick_count())) {
      renderer->render(simulation.world(), options.width, options.height);
      frames.write(tick, context->read_pixels());
    }
    progress.update(tick + 1, player.tick_count());
  }
  const ecs::World& world = simulation.world();
  contour::ContourDocument document{*world.read_singleton<Skeleton>(), {}};
  if (const Contour* c = world.read_singleton<Contour>()) document.contour = *c;
  if (options.save_path) contour::save_document(document, *options.save_path);
  if (options.svg_path) contour::export_svg(document.contour, *options.svg_path);
  std::printf("studio: %u ticks, %zu skeleton nodes, %zu contour loops", player.tick_count(), document.skeleton.nodes.size(),
              document.contour.loops.size());
  if (frames.written() > 0) std::printf(", wrote %u frames to %s", frames.written(), frames.folder().c_str());
  std::printf(", final hash %s\n", hex64(simulation.world().state_hash().combined).c_str());
  return 0;
}

}  // namespace sks::game
