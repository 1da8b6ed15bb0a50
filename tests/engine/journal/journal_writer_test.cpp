#include "engine/journal/journal_writer.hpp"

#include <gtest/gtest.h>

#include "engine/journal/journal_reader.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/support/full_disk.hpp"

namespace sks::journal {
namespace {

TEST(JournalWriter, AFullDiskStopsTheWriterOnceAndKeepsWhatItWrote) {
  test::TempDir dir;
  const auto path = dir / "full.ssrec";
  const auto per_tick = test::synthetic_pen_session(2000, 266.0);
  JournalHeader header;
  header.mode = "draw";
  JournalWriterOptions options;
  options.sync_to_disk = false;
  std::size_t throws = 0;
  std::uint32_t stopped_at = 0;
  {
    const test::FullDisk full(8192);
    JournalWriter writer(path, header, options);
    for (std::uint32_t t = 0; t < 2000; ++t) {
      writer.record_events(t, per_tick[t]);
      try {
        writer.end_tick(t, test::fake_hash(t));
      } catch (const std::runtime_error& e) {
        ++throws;
        stopped_at = t;
        EXPECT_NE(std::string(e.what()).find(path.string() + ": cannot write the journal: File too large"), std::string::npos)
            << e.what();
      }
    }
    EXPECT_NO_THROW(writer.flush());
    EXPECT_EQ(writer.failure().find(path.string() + ": cannot write the journal"), 0u) << writer.failure();
    EXPECT_NO_THROW(writer.close());
    EXPECT_GT(writer.ticks_written(), 0u);
    EXPECT_LE(writer.ticks_written(), stopped_at);
  }
  EXPECT_EQ(throws, 1u) << "a stopped writer drops what comes after, silently";
  // What the file holds reads back: its complete chunks, then the torn one said as damage.
  const JournalContents back = load_journal(path);
  EXPECT_GT(back.tick_count(), 0u);
  EXPECT_LE(back.tick_count(), stopped_at);
  for (std::uint32_t t = 0; t < back.tick_count(); ++t) {
    const Chunk* chunk = nullptr;
    for (const Chunk& c : back.chunks)
      if (t >= c.first_tick && t < c.first_tick + c.tick_count) chunk = &c;
    ASSERT_NE(chunk, nullptr);
    EXPECT_EQ(chunk->tick_hashes[t - chunk->first_tick], test::fake_hash(t).combined);
  }
}

}  // namespace
}  // namespace sks::journal
