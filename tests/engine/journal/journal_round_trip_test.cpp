#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/journal/journal_writer.hpp"
#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::journal {
namespace {

using test::fake_hash;
using test::synthetic_pen_session;
using test::TempDir;

JournalHeader sample_header() {
  JournalHeader h;
  h.mode = "draw";
  h.engine_version = "0.1.0";
  h.build = "test";
  h.scene = "scenes/site.gltf";
  h.scene_hash = 0xABCDu;
  h.seed = 77;
  h.source = "unit test";
  return h;
}

// Writes `ticks` of the synthetic session and returns the events in order.
std::vector<input::InputEvent> write_session(const std::filesystem::path& path, std::uint32_t ticks,
                                             JournalWriterOptions options = {}) {
  options.sync_to_disk = false;
  const auto per_tick = synthetic_pen_session(ticks, 266.0);
  std::vector<input::InputEvent> all;
  JournalWriter writer(path, sample_header(), options);
  for (std::uint32_t t = 0; t < ticks; ++t) {
    writer.record_events(t, per_tick[t]);
    all.insert(all.end(), per_tick[t].begin(), per_tick[t].end());
    writer.end_tick(t, fake_hash(t));
  }
  writer.close();
  return all;
}

TEST(JournalRoundTrip, HeaderEventsAndEveryTickHashComeBack) {
  TempDir dir;
  const auto events = write_session(dir / "s.ssrec", 400);
  const JournalContents c = load_journal(dir / "s.ssrec");
  EXPECT_FALSE(c.damage.has_value());
  EXPECT_EQ(c.header.seed, 77u);
  EXPECT_EQ(c.header.scene, "scenes/site.gltf");
  EXPECT_EQ(c.header.source, "unit test");
  EXPECT_EQ(c.header.tick_rate, 60);
  EXPECT_EQ(c.tick_count(), 400u);
  const input::InputTrack track = c.to_track();
  EXPECT_EQ(track.events, events);
  std::uint32_t tick = 0;
  for (const Chunk& chunk : c.chunks) {
    ASSERT_EQ(chunk.first_tick, tick);
    for (std::uint32_t i = 0; i < chunk.tick_count; ++i, ++tick) {
      const ecs::StateHash expected = fake_hash(tick);
      ASSERT_EQ(chunk.tick_hashes[i], expected.combined);
      for (std::size_t p = 0; p < expected.parts.size(); ++p)
        ASSERT_EQ(chunk.part_fragments[i * chunk.part_ids.size() + p], hash_fragment(expected.parts[p].hash));
    }
  }
}

TEST(JournalRoundTrip, ChunksCloseEverySecondAndAtEveryPenUp) {
  TempDir dir;
  const auto events = write_session(dir / "s.ssrec", 600);
  const JournalContents c = load_journal(dir / "s.ssrec");
  for (const Chunk& chunk : c.chunks) {
    EXPECT_LE(chunk.tick_count, 60u);
    // A release may only be the last event of its chunk's ticks: the chunk closes on it.
    for (std::size_t i = 0; i < chunk.events.size(); ++i)
      if (chunk.events[i].kind == input::EventKind::pen_up) {
        EXPECT_EQ(chunk.events[i].tick, chunk.first_tick + chunk.tick_count - 1);
      }
  }
  EXPECT_GT(c.chunks.size(), 10u);
}

TEST(JournalRoundTrip, AnExistingFileIsNeverOverwritten) {
  TempDir dir;
  const std::vector<std::uint8_t> precious{1, 2, 3};
  write_file_atomically(dir / "keep.ssrec", precious);
  EXPECT_THROW(JournalWriter(dir / "keep.ssrec", sample_header()), std::runtime_error);
  EXPECT_EQ(read_whole_file(dir / "keep.ssrec"), precious);
}

TEST(JournalRoundTrip, AContinuedJournalReadsBackAsOneSession) {
  TempDir dir;
  const auto first = write_session(dir / "s.ssrec", 100);
  const auto per_tick = synthetic_pen_session(160, 266.0);
  {
    JournalWriter writer(dir / "s.ssrec", ContinuedJournal{100}, {60, false});
    for (std::uint32_t t = 100; t < 160; ++t) {
      writer.record_events(t, per_tick[t]);
      writer.end_tick(t, fake_hash(t));
    }
    writer.close();
    EXPECT_EQ(writer.ticks_written(), 160u);
  }
  const JournalContents c = load_journal(dir / "s.ssrec");
  EXPECT_FALSE(c.damage.has_value());
  EXPECT_EQ(c.header.source, "unit test") << "the header is the original's";
  ASSERT_EQ(c.tick_count(), 160u);
  std::vector<input::InputEvent> expected;
  for (std::uint32_t t = 0; t < 160; ++t) expected.insert(expected.end(), per_tick[t].begin(), per_tick[t].end());
  EXPECT_EQ(c.to_track().events, expected);
  EXPECT_EQ(c.chunks.back().tick_hashes.back(), fake_hash(159).combined);
}

TEST(JournalRoundTrip, ContinuingAJournalThatIsNotThereFailsByName) {
  TempDir dir;
  try {
    JournalWriter writer(dir / "gone.ssrec", ContinuedJournal{5});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gone.ssrec"), std::string::npos) << e.what();
  }
}

TEST(JournalRoundTrip, ANewComponentPoolStartsANewChunkWithItsTickEvents) {
  TempDir dir;
  {
    JournalWriter writer(dir / "s.ssrec", sample_header(), {60, false});
    input::InputEvent e;
    e.kind = input::EventKind::key_down;
    e.key = 'A';
    for (std::uint32_t t = 0; t < 10; ++t) {
      e.tick = t;
      writer.record_events(t, std::span(&e, 1));
      writer.end_tick(t, fake_hash(t, t < 5 ? 3 : 4));
    }
  }
  const JournalContents c = load_journal(dir / "s.ssrec");
  ASSERT_EQ(c.chunks.size(), 2u);
  EXPECT_EQ(c.chunks[0].tick_count, 5u);
  EXPECT_EQ(c.chunks[0].events.size(), 5u);
  EXPECT_EQ(c.chunks[1].part_ids.size(), 4u);
  EXPECT_EQ(c.chunks[1].events.front().tick, 5u);
}

TEST(JournalSize, AnHourOfPenInputAt266HzStaysUnder20MB) {
  TempDir dir;
  const std::uint32_t hour = 60 * 60 * 60;
  write_session(dir / "hour.ssrec", hour);
  const auto size = std::filesystem::file_size(dir / "hour.ssrec");
  RecordProperty("journal_bytes_per_hour", std::to_string(size));
  EXPECT_LT(size, 20u * 1000 * 1000) << size << " bytes";
}

}  // namespace
}  // namespace sks::journal
