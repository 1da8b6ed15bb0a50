// `sketchstage present SCENE --script S`: a scripted presentation of a site, off-screen: the
// walkthrough and the gestures of the script played at 60 ticks per second, recorded when asked,
// and the presented deformations saved into a glTF.

#include <cstdio>
#include <optional>

#include "engine/core/hex.hpp"
#include "engine/input/script.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/presentation_session.hpp"
#include "game/progress_bar.hpp"
#include "game/session.hpp"
#include "systems/dispatch/operator_dispatch.hpp"

namespace sks::game {

int run_present_script(const PresentOptions& options) {
  const PresentationScene scene = load_presentation_scene(options.scene_path);
  const input::InputTrack track = input::load_script(*options.script_path, tick_rate);
  Simulation simulation = make_presentation_simulation(0, scene, presentation_gesture_set_text());
  TrackPlayer player(simulation, track);
  std::optional<journal::JournalWriter> journal;
  if (options.record_path) {
    journal.emplace(*options.record_path, presentation_journal_header(options.scene_path, 0));
    player.attach_recorder(&*journal);
  }
  ProgressBar progress("present");
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    if (journal) journal->end_tick(tick, simulation.world().state_hash());
    progress.update(tick + 1, player.tick_count());
  }
  if (journal) journal->close();
  if (options.save_path) save_presentation_scene(presented_scene(scene, simulation.world()), options.scene_path, *options.save_path);
  std::printf("present: %u ticks, %s, final hash %s\n", player.tick_count(), systems::presentation_hud_line(simulation.world()).c_str(),
              hex64(simulation.world().state_hash().combined).c_str());
  return 0;
}

}  // namespace sks::game
