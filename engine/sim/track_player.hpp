#pragma once
// Plays a recorded or scripted track into a Simulation, one tick at a time, through an InputGate
// (the one door for outside events), so replay, verify, record and hash all feed input alike.

#include <cstdint>

#include "engine/input/input_gate.hpp"
#include "engine/input/input_track.hpp"
#include "engine/sim/simulation.hpp"

namespace sks {

class TrackPlayer {
 public:
  // Both must outlive the player. The simulation may already be past tick 0 (a restored
  // snapshot): play goes on from its next tick.
  TrackPlayer(Simulation& simulation, const input::InputTrack& track) : simulation_(simulation), track_(track) {
    gate_.play(track);
  }

  bool finished() const { return simulation_.next_tick() >= track_.tick_count; }
  std::uint32_t tick_count() const { return track_.tick_count; }

  // Runs the next tick on its recorded events and returns its number.
  std::uint32_t step() {
    const std::uint32_t tick = simulation_.next_tick();
    simulation_.step(gate_.take(tick));
    return tick;
  }

  // Records what the gate hands over (the journal writer, when recording a script).
  void attach_recorder(input::InputRecorder* recorder) { gate_.attach_recorder(recorder); }

 private:
  Simulation& simulation_;
  const input::InputTrack& track_;
  input::InputGate gate_;
};

}  // namespace sks
