// Any bytes given as a journal: a JournalError, or the intact chunks and where the damage starts;
// the intact part then replays through the drawing systems. Never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/input/input_gate.hpp"
#include "engine/journal/journal_reader.hpp"
#include "game/session.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sks::journal::JournalContents contents;
  try {
    contents = sks::journal::read_journal(std::span(data, size), "fuzz.ssrec");
  } catch (const sks::journal::JournalError&) {
    return 0;
  }
  const sks::input::InputTrack track = contents.to_track();
  sks::Simulation simulation = sks::game::make_drawing_simulation(contents.header.seed);
  sks::input::InputGate gate;
  gate.play(track);
  // Bounded: a crafted header may claim a long session.
  const std::uint32_t ticks = track.tick_count < 4096 ? track.tick_count : 4096;
  for (std::uint32_t tick = 0; tick < ticks; ++tick) {
    simulation.step(gate.take(tick));
    simulation.world().state_hash();
  }
  return 0;
}
