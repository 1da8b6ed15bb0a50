#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>

#include "components/contour.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/hex.hpp"
#include "engine/input/script.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/platform/headless_context.hpp"
#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/frame_writer.hpp"
#include "game/progress_bar.hpp"
#include "game/session.hpp"
#include "game/session_recovery.hpp"
#include "game/studio_session.hpp"
#include "game/studio_start.hpp"
#include "game/unfinished_sessions.hpp"
#include "game/window_playback.hpp"
#include "systems/contour/contour_document.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {

namespace {

void write_results(const StudioOptions& options, const ecs::World& world) {
  const contour::ContourDocument document = current_document(world);
  if (options.save_path) contour::save_document(document, *options.save_path);
  if (options.svg_path) contour::export_svg(document.contour, *options.svg_path);
}

void print_summary(const char* what, std::uint32_t ticks, const ecs::World& world) {
  const contour::ContourDocument document = current_document(world);
  std::printf("%s: %u ticks, %zu skeleton nodes, %zu contour loops", what, ticks, document.skeleton.nodes.size(),
              document.contour.loops.size());
}

std::optional<Skeleton> opened_skeleton(const StudioOptions& options) {
  if (!options.document_path) return std::nullopt;
  return contour::open_document(*options.document_path).skeleton;
}

using TickDone = std::function<void(std::uint32_t tick)>;

// Frames only when asked for, so a run that only records or saves needs no GL.
void play_off_screen(const StudioOptions& options, TrackPlayer& player, Simulation& simulation, FrameWriter& frames, const TickDone& done) {
  std::optional<platform::HeadlessContext> context;
  std::optional<render::StrokeRenderer> renderer;
  if (options.frames_dir) {
    context.emplace(platform::HeadlessOptions{options.width, options.height});
    renderer.emplace(context->gl());
  }
  ProgressBar progress("studio");
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    done(tick);
    if (frames.wants(tick, player.tick_count())) {
      renderer->render(simulation.world(), options.width, options.height);
      frames.write(tick, context->read_pixels());
    }
    progress.update(tick + 1, player.tick_count());
  }
}

// As a scripted presentation plays: at 60 ticks a second, the frames read back from the window.
// False when no window can open: nothing has been played then.
bool play_in_studio_window(const StudioOptions& options, TrackPlayer& player, Simulation& simulation, FrameWriter& frames,
                           const TickDone& done) {
  platform::WindowOptions window_options;
  window_options.title = "sketchstage studio (scripted: " + *options.script_path + ")";
  window_options.width = options.width;
  window_options.height = options.height;
  std::optional<platform::GlfwWindow> window = open_script_window(window_options, "studio");
  if (!window) return false;
  window->make_current();
  render::StrokeRenderer renderer(window->gl());
  const PlaybackTiming timing = play_in_window({*window, player, simulation, renderer}, [&](std::uint32_t tick) {
    done(tick);
    if (!frames.wants(tick, player.tick_count())) return;
    const platform::PixelSize size = window->framebuffer_size();
    renderer.render(simulation.world(), size.width, size.height);
    frames.write(tick, window->read_back_buffer());
  });
  std::printf("studio: drew %u frames in %.1f s (%.1f frames per second)\n", timing.frames, timing.seconds, timing.frames_per_second());
  return true;
}

int run_studio_script(const StudioOptions& options) {
  const input::InputTrack track = input::load_script(*options.script_path, tick_rate);
  const std::optional<Skeleton> opened = opened_skeleton(options);
  Simulation simulation = opened ? make_studio_simulation(0, *opened) : make_studio_simulation(0);
  TrackPlayer player(simulation, track);
  std::optional<journal::JournalWriter> journal;
  if (options.record_path) {
    journal.emplace(*options.record_path, make_studio_header(*options.script_path, *options.record_path, opened));
    player.attach_recorder(&*journal);
  }
  FrameWriter frames(options.frames_dir, options.every);
  const auto end_tick = [&](std::uint32_t tick) {
    if (journal) journal->end_tick(tick, simulation.world().state_hash());
  };
  const bool windowed = !options.headless && play_in_studio_window(options, player, simulation, frames, end_tick);
  if (!windowed) play_off_screen(options, player, simulation, frames, end_tick);
  if (journal) journal->close();
  write_results(options, simulation.world());
  print_summary("studio", player.tick_count(), simulation.world());
  if (frames.written() > 0) std::printf(", wrote %u frames to %s", frames.written(), frames.folder().c_str());
  std::printf(", final hash %s\n", hex64(simulation.world().state_hash().combined).c_str());
  return 0;
}

// Restores a journal's session and writes the document, without a window.
int recover_headless(const StudioOptions& options) {
  if (!options.save_path && !options.svg_path)
    throw std::runtime_error("--recover --headless needs --save DOC.json or --svg OUT.svg: where the recovered shape goes");
  RecoveredSession recovered = recover_on_terminal(recover_studio, *options.recover_path);
  write_results(options, recovered.simulation.world());
  dismiss_unfinished_session(*options.recover_path);
  print_summary("recovered", recovered.ticks, recovered.simulation.world());
  std::printf(", final hash %s\n", hex64(recovered.simulation.world().state_hash().combined).c_str());
  return 0;
}

}  // namespace

int run_studio(const StudioOptions& options) {
  if (options.script_path && options.recover_path) throw std::runtime_error("--script and --recover cannot go together");
  // A save that cannot succeed is refused before the work that it would save.
  if (options.save_path) check_can_save(*options.save_path);
  if (options.svg_path) check_can_save(*options.svg_path);
  if (options.script_path) return run_studio_script(options);
  if (options.recover_path && options.headless) return recover_headless(options);
  if (options.headless) throw std::runtime_error("--headless needs --script S or --recover JOURNAL: a live studio needs a window");
  return run_studio_window(options);
}

}  // namespace sks::game
