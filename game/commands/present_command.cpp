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
#include "engine/platform/glfw_window.hpp"
#include "engine/platform/headless_context.hpp"
#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/frame_writer.hpp"
#include "game/presentation_session.hpp"
#include "game/progress_bar.hpp"
#include "game/session.hpp"
#include "game/window_playback.hpp"
#include "systems/dispatch/operator_dispatch.hpp"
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
        track(input::load_script(*options.script_path, tick_rate)),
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

// Off-screen: frames only when asked for, so a run that only records or saves needs no GL.
void play_headless(ScriptedPresentation& p, const PresentOptions& options) {
  std::optional<platform::HeadlessContext> context;
  std::unique_ptr<render::PresentationView> view;
  if (options.frames_dir) {
    context.emplace(platform::HeadlessOptions{options.width, options.height});
    context->make_current();
    view = std::make_unique<render::PresentationView>(context->gl());
  }
  ProgressBar progress("present");
  const std::uint32_t ticks = p.player.tick_count();
  while (!p.player.finished()) {
    const std::uint32_t tick = p.player.step();
    p.end_tick(tick);
    if (view && p.frames.wants(tick, ticks)) {
      view->draw(p.simulation.world(), options.width, options.height, 1.0);
      p.frames.write(tick, context->read_pixels());
    }
    progress.update(tick + 1, ticks);
  }
}

// False when no window can open: nothing has been played then.
bool play_windowed(ScriptedPresentation& p, const PresentOptions& options) {
  platform::WindowOptions window_options;
  window_options.title = "sketchstage present: " + options.scene_path + " (scripted: " + *options.script_path + ")";
  window_options.width = options.width;
  window_options.height = options.height;
  std::optional<platform::GlfwWindow> opened = open_script_window(window_options, "present");
  if (!opened) return false;
  platform::GlfwWindow& window = *opened;
  window.make_current();
  render::PresentationView view(window.gl());
  const std::uint32_t ticks = p.player.tick_count();
  const PlaybackTiming timing = play_in_window({window, p.player, p.simulation, view}, [&](std::uint32_t tick) {
    p.end_tick(tick);
    if (!p.frames.wants(tick, ticks)) return;
    const platform::PixelSize size = window.framebuffer_size();
    view.draw(p.simulation.world(), size.width, size.height, 1.0);
    p.frames.write(tick, window.read_back_buffer());
  });
  std::printf("present: drew %u frames in %.1f s (%.1f frames per second)\n", timing.frames, timing.seconds,
              timing.frames_per_second());
  return true;
}

}  // namespace

int run_present_script(const PresentOptions& options) {
  if (options.save_path) gltf::check_save_target(*options.save_path);
  ScriptedPresentation p(options);
  const bool windowed = !options.headless && play_windowed(p, options);
  if (!windowed) play_headless(p, options);
  if (p.journal) p.journal->close();
  const std::uint32_t played = p.simulation.next_tick();
  if (options.save_path) save_presentation_scene(presented_scene(p.scene, p.simulation.world()), options.scene_path, *options.save_path);
  std::printf("present: %u of %u ticks%s, %s, final hash %s\n", played, p.player.tick_count(),
              windowed ? " in a window" : " headless", systems::presentation_hud_line(p.simulation.world()).c_str(),
              hex64(p.simulation.world().state_hash().combined).c_str());
  if (p.frames.written() > 0) std::printf("present: wrote %u frames to %s\n", p.frames.written(), p.frames.folder().c_str());
  return 0;
}

}  // namespace sks::game
