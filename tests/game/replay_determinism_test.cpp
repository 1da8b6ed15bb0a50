#include <gtest/gtest.h>

#include "engine/ecs/snapshot.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/sim/verify.hpp"
#include "game/session_input.hpp"
#include "game/draw/drawing_session.hpp"
#include "tests/game/game_test_support.hpp"
#include "tests/support/track_hashes.hpp"

namespace sks::game {
namespace {

std::vector<std::uint64_t> hash_stream(const input::InputTrack& track) {
  Simulation sim = make_drawing_simulation(0);
  return test::play_and_hash(sim, track);
}

TEST(ReplayDeterminism, TheSameScriptGivesTheSameHashAtEveryTick) {
  const input::InputTrack track = test::demo_track();
  const auto first = hash_stream(track);
  const auto second = hash_stream(track);
  ASSERT_EQ(first.size(), track.tick_count);
  for (std::size_t t = 0; t < first.size(); ++t) ASSERT_EQ(first[t], second[t]) << "tick " << t;
}

TEST(ReplayDeterminism, IncrementalHashEqualsAFullRehashAtEveryTick) {
  const input::InputTrack track = test::demo_track();
  Simulation sim = make_drawing_simulation(0);
  TrackPlayer player(sim, track);
  while (!player.finished()) {
    const std::uint32_t t = player.step();
    const std::uint64_t incremental = sim.world().state_hash().combined;
    ASSERT_EQ(incremental, sim.world().state_hash(ecs::HashMode::full).combined) << "tick " << t;
  }
}

TEST(ReplayDeterminism, ResumingFromAMidwaySnapshotGivesTheSameHashes) {
  const input::InputTrack track = test::demo_track();
  const auto reference = hash_stream(track);
  for (const std::uint32_t split : {1u, 95u, 250u, track.tick_count - 2}) {
    Simulation sim = make_drawing_simulation(0);
    TrackPlayer player(sim, track);
    while (sim.next_tick() < split) player.step();
    const ecs::WorldSnapshot saved = sim.world().snapshot();
    // Run on to the end, then go back and replay the rest from the snapshot.
    while (!player.finished()) player.step();
    sim.world().restore(saved);
    TrackPlayer again(sim, track);
    while (!again.finished()) {
      const std::uint32_t t = again.step();
      ASSERT_EQ(sim.world().state_hash().combined, reference[t]) << "split " << split << " tick " << t;
    }
  }
}

// The journal in tests/ was recorded by an earlier build: this build must compute the same hash at
// every tick. When the drawing simulation changes on purpose, record it again:
//   sketchstage record --script assets/scripts/demo.txt --out tests/engine/journal/fixtures/demo_v1.ssrec
TEST(ReplayDeterminism, AJournalRecordedByAnEarlierBuildVerifies) {
  const SessionInput input = load_session_input(std::string(SKETCHSTAGE_SOURCE_DIR) + "/tests/engine/journal/fixtures/demo_v1.ssrec");
  ASSERT_TRUE(input.journal.has_value());
  Simulation replay = make_session_simulation(input);
  const VerifyReport report = verify_journal(*input.journal, replay);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  EXPECT_EQ(report.ticks_verified, 525u);
}

TEST(ReplayDeterminism, ADifferentInputGivesADifferentHash) {
  input::InputTrack track = test::demo_track();
  const auto reference = hash_stream(track);
  track.events[40].x += 1;  // 1/256 pixel
  const auto changed = hash_stream(track);
  const std::uint32_t tick = track.events[40].tick;
  EXPECT_EQ(changed[tick - 1], reference[tick - 1]);
  EXPECT_NE(changed[tick], reference[tick]);
  EXPECT_NE(changed.back(), reference.back());
}

}  // namespace
}  // namespace sks::game
