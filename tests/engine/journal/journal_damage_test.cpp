#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/journal/journal_writer.hpp"
#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::journal {
namespace {

struct SmallJournal {
  std::vector<std::uint8_t> bytes;
  std::vector<std::size_t> chunk_ends;  // offset after each chunk
  std::size_t header_size = 0;
};

SmallJournal make_small_journal() {
  test::TempDir dir;
  const auto per_tick = test::synthetic_pen_session(150, 120.0);
  {
    JournalWriter writer(dir / "j.ssrec", JournalHeader{}, {20, false});
    for (std::uint32_t t = 0; t < 150; ++t) {
      writer.record_events(t, per_tick[t]);
      writer.end_tick(t, test::fake_hash(t, 3));
    }
  }
  SmallJournal j;
  j.bytes = read_whole_file(dir / "j.ssrec");
  std::size_t offset = 0;
  decode_header(j.bytes, offset);
  j.header_size = offset;
  while (offset < j.bytes.size()) {
    std::size_t size = 0;
    decode_chunk(std::span(j.bytes).subspan(offset), offset, size);
    offset += size;
    j.chunk_ends.push_back(offset);
  }
  return j;
}

TEST(JournalDamage, TruncationAtEveryByteRecoversEveryCompleteChunk) {
  const SmallJournal j = make_small_journal();
  ASSERT_GE(j.chunk_ends.size(), 8u);
  for (std::size_t length = 0; length < j.bytes.size(); ++length) {
    const std::span<const std::uint8_t> torn(j.bytes.data(), length);
    if (length < j.header_size) {
      EXPECT_THROW(read_journal(torn, "torn.ssrec"), JournalError) << length;
      continue;
    }
    const JournalContents c = read_journal(torn, "torn.ssrec");
    std::size_t complete = 0;
    while (complete < j.chunk_ends.size() && j.chunk_ends[complete] <= length) ++complete;
    ASSERT_EQ(c.chunks.size(), complete) << "length " << length;
    const bool on_boundary = length == j.header_size || (complete > 0 && j.chunk_ends[complete - 1] == length);
    ASSERT_EQ(c.damage.has_value(), !on_boundary) << "length " << length;
    if (c.damage) {
      EXPECT_EQ(c.damage->offset, complete == 0 ? j.header_size : j.chunk_ends[complete - 1]);
    }
  }
}

TEST(JournalDamage, AFlippedByteInAnyChunkIsDetectedThere) {
  const SmallJournal j = make_small_journal();
  std::size_t start = j.header_size;
  for (std::size_t chunk = 0; chunk < j.chunk_ends.size(); ++chunk) {
    for (const std::size_t offset : {start, start + 5, (start + j.chunk_ends[chunk]) / 2, j.chunk_ends[chunk] - 1}) {
      std::vector<std::uint8_t> bad = j.bytes;
      bad[offset] ^= 0x10;
      const JournalContents c = read_journal(bad, "flipped.ssrec");
      ASSERT_TRUE(c.damage.has_value()) << "chunk " << chunk << " byte " << offset;
      EXPECT_EQ(c.damage->chunk_index, chunk);
      EXPECT_EQ(c.damage->offset, start);
      EXPECT_EQ(c.chunks.size(), chunk);
      EXPECT_NE(describe_damage(c, "flipped.ssrec").find("flipped.ssrec: damaged from byte " + std::to_string(start)),
                std::string::npos);
    }
    start = j.chunk_ends[chunk];
  }
}

TEST(JournalDamage, AFlippedHeaderByteMakesTheFileUnreadableWithAMessage) {
  const SmallJournal j = make_small_journal();
  for (std::size_t offset = 0; offset < j.header_size; ++offset) {
    std::vector<std::uint8_t> bad = j.bytes;
    bad[offset] ^= 0x01;
    try {
      read_journal(bad, "h.ssrec");
      FAIL() << "header byte " << offset;
    } catch (const JournalError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("h.ssrec: ", 0), 0u) << e.what();
    }
  }
}

std::string header_error(const std::vector<std::uint8_t>& bytes) {
  try {
    read_journal(bytes, "h.ssrec");
  } catch (const JournalError& e) {
    return e.what();
  }
  return "read";
}

TEST(JournalDamage, AHeaderSaysWhereAndWhatIsWrong) {
  const SmallJournal j = make_small_journal();
  EXPECT_EQ(header_error({}), "h.ssrec: unreadable journal header at byte 0: the file is empty");
  EXPECT_EQ(header_error({'S', 'S', 'R'}), "h.ssrec: unreadable journal header at byte 3: file ends inside the header");
  EXPECT_EQ(header_error(std::vector<std::uint8_t>(j.bytes.begin(), j.bytes.begin() + 10)),
            "h.ssrec: unreadable journal header at byte 10: file ends inside the header");
  EXPECT_EQ(header_error({'S', 'S', 'R', 'E', 'X', 0x1A, '\n', 0}),
            "h.ssrec: unreadable journal header at byte 0: not a sketchstage journal (bad magic)");
  // A later version is named as such, whatever its header's checksum.
  std::vector<std::uint8_t> later = j.bytes;
  later[12] = 2;
  EXPECT_EQ(header_error(later), "h.ssrec: unreadable journal header at byte 12: format version 2 is not supported (this build reads 1)");
}

TEST(JournalDamage, GarbageAfterTheLastChunkIsReportedNotFatal) {
  SmallJournal j = make_small_journal();
  const std::size_t good = j.bytes.size();
  j.bytes.insert(j.bytes.end(), {'S', 'S', 'C', 'K', 0xFF, 0xFF, 0xFF, 0x7F});
  const JournalContents c = read_journal(j.bytes, "g.ssrec");
  EXPECT_EQ(c.chunks.size(), j.chunk_ends.size());
  ASSERT_TRUE(c.damage.has_value());
  EXPECT_EQ(c.damage->offset, good);
}

}  // namespace
}  // namespace sks::journal
