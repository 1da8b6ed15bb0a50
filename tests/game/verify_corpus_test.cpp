#include "game/verify_corpus.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "engine/journal/journal_writer.hpp"
#include "game/recording.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/game_test_support.hpp"

namespace sks::game {
namespace {

namespace fs = std::filesystem;
using Outcome = JournalVerdict::Outcome;

// A corpus with one journal of each outcome: two good ones (one in a subfolder), one whose
// hashes are not the session's (diverges at tick 0), one torn, and one that is not a journal.
struct Corpus {
  test::TempDir dir;
  Corpus() {
    fs::create_directories(dir / "sub");
    record_track(test::demo_track(), "demo", (dir / "good.ssrec").string());
    fs::copy_file(dir / "good.ssrec", dir / "sub" / "also_good.ssrec");
    {
      journal::JournalWriter writer(dir / "diverged.ssrec", make_journal_header("demo", 0));
      for (std::uint32_t tick = 0; tick < 10; ++tick) {
        writer.record_events(tick, {});
        writer.end_tick(tick, test::fake_hash(tick));
      }
      writer.close();
    }
    std::vector<std::uint8_t> bytes = read_whole_file(dir / "good.ssrec");
    bytes.resize(bytes.size() / 2);
    write_file_atomically(dir / "sub" / "torn.ssrec", bytes);
    std::ofstream(dir / "not_a_journal.ssrec") << "hello";
    std::ofstream(dir / "notes.txt") << "not looked at: not a .ssrec";
  }
};

TEST(VerifyCorpus, AFolderGivesItsJournalsInPathOrder) {
  Corpus corpus;
  const std::vector<fs::path> paths = expand_journal_paths({corpus.dir.path().string()});
  ASSERT_EQ(paths.size(), 5u);
  EXPECT_TRUE(std::is_sorted(paths.begin(), paths.end()));
  EXPECT_TRUE(std::none_of(paths.begin(), paths.end(), [](const fs::path& p) { return p.extension() != ".ssrec"; }));
}

TEST(VerifyCorpus, AFolderWithoutJournalsIsNamed) {
  test::TempDir dir;
  try {
    expand_journal_paths({dir.path().string()});
    FAIL() << "an empty folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir.path().string() + ": holds no journals"), std::string::npos) << e.what();
  }
}

TEST(VerifyCorpus, EachJournalGetsItsOutcomeInTheOrderNamedWhateverTheJobs) {
  Corpus corpus;
  const std::vector<fs::path> paths = expand_journal_paths({corpus.dir.path().string()});
  for (unsigned jobs : {1u, 3u, 8u}) {
    std::vector<fs::path> reported;
    const std::vector<JournalVerdict> verdicts =
        verify_journals(paths, jobs, [&](const JournalVerdict& v) { reported.push_back(v.path); });
    EXPECT_EQ(reported, paths) << jobs << " jobs";
    ASSERT_EQ(verdicts.size(), paths.size());
    for (const JournalVerdict& v : verdicts) {
      const std::string name = v.path.filename().string();
      const Outcome expected = name == "diverged.ssrec"        ? Outcome::diverged
                               : name == "torn.ssrec"          ? Outcome::damaged
                               : name == "not_a_journal.ssrec" ? Outcome::unreadable
                                                               : Outcome::passed;
      EXPECT_EQ(v.outcome, expected) << name << ": " << v.message;
      if (expected != Outcome::passed) {
        EXPECT_TRUE(v.message.starts_with(v.path.string())) << v.message;
      }
      if (expected == Outcome::diverged) {
        EXPECT_NE(v.message.find("tick 0 differs"), std::string::npos) << v.message;
      }
      if (expected == Outcome::passed) {
        EXPECT_EQ(v.ticks_verified, test::demo_track().tick_count);
      }
    }
  }
}

TEST(VerifyCorpus, ShardsPartitionTheFilesAndAddingOneMovesNoOther) {
  std::vector<fs::path> paths;
  for (int i = 0; i < 200; ++i) paths.push_back("corpus/session_" + std::to_string(i) + ".ssrec");
  const Shard shards[] = {{1, 4}, {2, 4}, {3, 4}, {4, 4}};
  std::set<fs::path> seen;
  for (const Shard& shard : shards) {
    std::size_t in = 0;
    for (const fs::path& path : paths) {
      if (!in_shard(path, shard)) continue;
      ++in;
      EXPECT_TRUE(seen.insert(path).second) << path << " is in two shards";
    }
    // A hash split is uneven, but not wildly: each of four holds about 50 of 200.
    EXPECT_GT(in, 25u);
    EXPECT_LT(in, 75u);
  }
  EXPECT_EQ(seen.size(), paths.size());
  // The shard of a file depends on its name only, however the path is spelled.
  EXPECT_EQ(in_shard("corpus/./session_3.ssrec", {2, 4}), in_shard("corpus/session_3.ssrec", {2, 4}));
}

TEST(VerifyCorpus, ShardTextIsKOfN) {
  ASSERT_TRUE(parse_shard("2/4"));
  EXPECT_EQ(parse_shard("2/4")->index, 2u);
  EXPECT_EQ(parse_shard("2/4")->count, 4u);
  for (const char* bad : {"0/4", "5/4", "1/0", "1", "/4", "2/", "a/b", "-1/4", "1/4/2", "99999999999/1"})
    EXPECT_FALSE(parse_shard(bad)) << bad;
}

}  // namespace
}  // namespace sks::game
