// `sketchstage present SCENE --script S`: a scripted presentation of a site, played at 60 ticks
// per second in a window, or off-screen with --headless (frames written when asked); recorded
// when asked, and the presented deformations saved into a glTF.

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "engine/core/hex.hpp"
#include "engine/gltf/scene_files.hpp"
#include "engine/input/script.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/frame_writer.hpp"
#include "game/presentation/presentation_session.hpp"
#include "game/presentation/scene/scene_notices.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/track_playback.hpp"
#include "systems/render/presentation_hud.hpp"
#include "systems/render/presentation_view.hpp"

namespace sks::game {

namespace {

struct ScriptedPresentation {
  PresentationScene scene;
  input::InputTrack track;
  Simulation simulation;
  TrackPlayer player;
  std::optional<journal::JournalWriter> journal;
  FrameWriter frames;

  explicit ScriptedPresentation(const PresentOptions& options)
      : scene(load_presentation_scene(options.scene_path)),
        track(input::load_script(*options.script_path, tick_rate, {options.max_hours})),
        simulation(make_presentation_simulation(0, scene, presentation_gesture_set_text())),
        player(simulation, track),
        frames(options.frames_dir, options.every) {
    if (options.record_path) {
      journal.emplace(*options.record_path, presentation_journal_header(options.scene_path, 0));
      player.attach_recorder(&*journal);
    }
  }

  void end_tick(std::uint32_t tick) {
    if (journal) journal->end_tick(tick, simulation.world().state_hash());
  }
};

}  // namespace

int run_present_script(const PresentOptions& options) {
  if (options.save_path) gltf::check_save_target(*options.save_path);
  ScriptedPresentation p(options);
  print_scene_warnings(p.scene, options.scene_path);
  TrackPlayback playback{p.player, p.simulation, p.frames,
                         [&](const gl::Api& api) {
                           auto view = std::make_unique<render::PresentationView>(api);
                           view->set_initial_style(options.style);
                           return view;
                         }};
  playback.after_tick = [&](std::uint32_t tick) { p.end_tick(tick); };
  playback.what = "present";
  playback.width = options.width;
  playback.samples = options.msaa;
  playback.gl = options.gl;
  playback.height = options.height;
  const bool windowed =
      play_track(playback, options.headless, "sketchstage present: " + options.scene_path + " (scripted: " + *options.script_path + ")");
  if (p.journal) p.journal->close();
  const std::uint32_t played = p.simulation.next_tick();
  if (options.save_path) save_presentation_scene(presented_scene(p.scene, p.simulation.world()), options.scene_path, *options.save_path);
  std::printf("present: %u of %u ticks%s, %s, final hash %s\n", played, p.player.tick_count(),
              windowed ? " in a window" : " headless", render::presentation_hud_line(p.simulation.world()).c_str(),
              hex64(p.simulation.world().state_hash().combined).c_str());
  if (p.frames.written() > 0) std::printf("present: wrote %u frames to %s\n", p.frames.written(), p.frames.folder().c_str());
  return 0;
}

}  // namespace sks::game
