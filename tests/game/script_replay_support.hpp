#pragma once
// A script written from a journal (`sketchstage script`) must replay to the journal's state hash
// at every tick: the first tick that differs fails the test and is named.

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "engine/input/input_track.hpp"
#include "engine/sim/track_player.hpp"
#include "game/session_input.hpp"

namespace sks::test {

inline void expect_track_replays_journal(const game::SessionInput& journal_input, const input::InputTrack& track) {
  ASSERT_TRUE(journal_input.journal.has_value());
  std::vector<std::uint64_t> hashes;
  for (const journal::Chunk& chunk : journal_input.journal->chunks)
    hashes.insert(hashes.end(), chunk.tick_hashes.begin(), chunk.tick_hashes.end());
  ASSERT_EQ(track.tick_count, hashes.size());
  Simulation replay = game::make_session_simulation(journal_input);
  TrackPlayer player(replay, track);
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    ASSERT_EQ(replay.world().state_hash().combined, hashes[tick]) << "the script's replay differs first at tick " << tick;
  }
}

}  // namespace sks::test
