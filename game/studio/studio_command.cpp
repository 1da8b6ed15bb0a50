#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "components/contour.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/hex.hpp"
#include "engine/input/script.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/frame_writer.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/session_recovery.hpp"
#include "game/studio/studio_session.hpp"
#include "game/studio/studio_start.hpp"
#include "game/unfinished_sessions.hpp"
#include "game/track_playback.hpp"
#include "systems/studio/contour_document.hpp"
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

int run_studio_script(const StudioOptions& options) {
  const input::InputTrack track = input::load_script(*options.script_path, tick_rate, {options.max_hours});
  const std::optional<Skeleton> opened = opened_skeleton(options);
  Simulation simulation = opened ? make_studio_simulation(0, *opened) : make_studio_simulation(0);
  TrackPlayer player(simulation, track);
  std::optional<journal::JournalWriter> journal;
  if (options.record_path) {
    journal.emplace(*options.record_path, make_studio_header(*options.script_path, *options.record_path, opened));
    player.attach_recorder(&*journal);
  }
  FrameWriter frames(options.frames_dir, options.every);
  TrackPlayback playback{player, simulation, frames, [](const gl::Api& api) { return std::make_unique<render::StrokeRenderer>(api); }};
  playback.after_tick = [&](std::uint32_t tick) {
    if (journal) journal->end_tick(tick, simulation.world().state_hash());
  };
  playback.what = "studio";
  playback.samples = options.msaa;
  playback.width = options.width;
  playback.height = options.height;
  play_track(playback, options.headless, "sketchstage studio (scripted: " + *options.script_path + ")");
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
