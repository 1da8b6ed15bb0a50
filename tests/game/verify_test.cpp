#include "engine/sim/verify.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "game/commands/commands.hpp"
#include "game/recording.hpp"
#include "game/draw/drawing_session.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/game_test_support.hpp"

namespace sks::game {
namespace {

journal::JournalContents recorded_demo(const test::TempDir& dir) {
  const auto path = dir / "demo.ssrec";
  record_track(test::demo_track(), "demo", path.string());
  return journal::load_journal(path);
}

TEST(Verify, ARecordedJournalVerifiesAtEveryTick) {
  test::TempDir dir;
  const journal::JournalContents journal = recorded_demo(dir);
  Simulation sim = make_drawing_simulation(journal.header.seed);
  const VerifyReport report = verify_journal(journal, sim);
  EXPECT_FALSE(report.divergence.has_value());
  EXPECT_EQ(report.ticks_verified, journal.tick_count());
  EXPECT_EQ(report.final_hash, journal.chunks.back().tick_hashes.back());
}

TEST(Verify, AChangedInputNamesTheFirstTickAndTheComponents) {
  test::TempDir dir;
  journal::JournalContents journal = recorded_demo(dir);
  // Move one pen sample of a stroke in the middle of the session by one pixel.
  journal::Chunk& chunk = journal.chunks[journal.chunks.size() / 2];
  input::InputEvent* sample = nullptr;
  for (input::InputEvent& e : chunk.events)
    if (e.kind == input::EventKind::pen_move && sample == nullptr) sample = &e;
  ASSERT_NE(sample, nullptr);
  sample->x += 256;
  Simulation sim = make_drawing_simulation(0);
  const VerifyReport report = verify_journal(journal, sim);
  ASSERT_TRUE(report.divergence.has_value());
  EXPECT_EQ(report.divergence->tick, sample->tick);
  EXPECT_EQ(report.ticks_verified, sample->tick);
  const auto& parts = report.divergence->differing_parts;
  EXPECT_NE(std::find(parts.begin(), parts.end(), "Stroke"), parts.end());
  EXPECT_NE(std::find(parts.begin(), parts.end(), "InputFrame"), parts.end());
  EXPECT_EQ(std::find(parts.begin(), parts.end(), "EditHistory"), parts.end());
  const std::string text = describe(*report.divergence);
  EXPECT_NE(text.find("tick " + std::to_string(sample->tick) + " differs"), std::string::npos) << text;
  EXPECT_NE(text.find("Stroke"), std::string::npos) << text;
}

VerifyOptions one_journal(const std::filesystem::path& path) {
  VerifyOptions options;
  options.paths = {path.string()};
  return options;
}

TEST(Verify, TheVerifyCommandFailsOnATruncatedJournal) {
  test::TempDir dir;
  const auto path = dir / "demo.ssrec";
  record_track(test::demo_track(), "demo", path.string());
  EXPECT_EQ(run_verify(one_journal(path)), 0);
  std::vector<std::uint8_t> bytes = read_whole_file(path);
  bytes.resize(bytes.size() - 10);
  write_file_atomically(dir / "torn.ssrec", bytes);
  EXPECT_EQ(run_verify(one_journal(dir / "torn.ssrec")), 1);
}

TEST(Verify, RecordingNeverReplacesAGoodFileWhenTheScriptIsBad) {
  test::TempDir dir;
  const auto path = dir / "demo.ssrec";
  record_track(test::demo_track(), "demo", path.string());
  const auto good = read_whole_file(path);
  const std::string bad = (dir / "bad.txt").string();
  const std::string text = "at 1 pen down 1 1\nat 0 pen up 1 1\n";
  write_file_atomically(bad, std::vector<std::uint8_t>(text.begin(), text.end()));
  RecordOptions options;
  options.script_path = bad;
  options.out_path = path.string();
  EXPECT_THROW(run_record(options), std::runtime_error);
  EXPECT_EQ(read_whole_file(path), good);
}

}  // namespace
}  // namespace sks::game
