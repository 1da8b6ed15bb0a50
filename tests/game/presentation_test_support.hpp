#pragma once
// Presentations for the game tests: the shipped gesture set, and a scripted presentation recorded
// to a journal as the live loop records it (each tick closed by its state hash).

#include <filesystem>
#include <string>

#include "engine/input/script.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/sim/track_player.hpp"
#include "game/presentation_session.hpp"
#include "game/session.hpp"

namespace sks::test {

inline std::string shipped_gestures() { return game::presentation_gesture_set_text(); }

// Plays `script` on `simulation`, a presentation of `scene_path`, recording it to `journal_path`.
inline void record_presentation(Simulation& simulation, const std::filesystem::path& scene_path, const std::string& script,
                                const std::filesystem::path& journal_path) {
  journal::JournalWriter writer(journal_path, game::presentation_journal_header(scene_path, 0));
  const input::InputTrack track = input::parse_script(script, "presentation.txt", game::tick_rate);
  TrackPlayer player(simulation, track);
  player.attach_recorder(&writer);
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    writer.end_tick(tick, simulation.world().state_hash());
  }
  writer.close();
}

}  // namespace sks::test
