// Any bytes given as a journal: a JournalError, or the intact chunks and where the damage starts;
// the intact part then replays through the drawing systems. Never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/sim/track_player.hpp"
#include "engine/journal/journal_reader.hpp"
#include "game/draw/drawing_session.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sks::journal::JournalContents contents;
  try {
    contents = sks::journal::read_journal(std::span(data, size), "fuzz.ssrec");
  } catch (const sks::journal::JournalError&) {
    return 0;
  }
  const sks::input::InputTrack track = contents.to_track();
  sks::Simulation simulation = sks::game::make_drawing_simulation(contents.header.seed);
  sks::TrackPlayer player(simulation, track);
  // Bounded: a crafted file may claim a long session.
  for (int tick = 0; tick < 4096 && !player.finished(); ++tick) {
    player.step();
    simulation.world().state_hash();
  }
  return 0;
}
