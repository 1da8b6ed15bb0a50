#pragma once
// Plays a track into a simulation and returns the state hash after every tick.

#include <cstdint>
#include <vector>

#include "engine/input/input_track.hpp"
#include "engine/sim/track_player.hpp"

namespace sks::test {

inline std::vector<std::uint64_t> play_and_hash(Simulation& simulation, const input::InputTrack& track) {
  TrackPlayer player(simulation, track);
  std::vector<std::uint64_t> hashes;
  while (!player.finished()) {
    player.step();
    hashes.push_back(simulation.world().state_hash().combined);
  }
  return hashes;
}

}  // namespace sks::test
