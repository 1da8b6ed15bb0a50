// Format versioning: a journal written by an older build (tests/engine/journal/fixtures, made by
// version 1 from assets/scripts/demo.txt) still opens with every event as it was recorded; a
// version this build does not know is refused by number.

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "engine/input/script.hpp"
#include "engine/journal/journal_format.hpp"
#include "engine/journal/journal_reader.hpp"

namespace sks::journal {
namespace {

const std::filesystem::path source_dir = SKETCHSTAGE_SOURCE_DIR;

TEST(JournalVersions, AVersionOneJournalStillOpensWithItsEvents) {
  const JournalContents journal = load_journal(source_dir / "tests/engine/journal/fixtures/demo_v1.ssrec");
  EXPECT_EQ(journal.header.version, 1);
  EXPECT_EQ(journal.header.mode, "draw");
  EXPECT_FALSE(journal.damage.has_value());
  const input::InputTrack script = input::load_script((source_dir / "assets/scripts/demo.txt").string(), 60);
  EXPECT_EQ(journal.tick_count(), script.tick_count);
  std::vector<input::InputEvent> recorded;
  for (const Chunk& chunk : journal.chunks) recorded.insert(recorded.end(), chunk.events.begin(), chunk.events.end());
  EXPECT_EQ(recorded, script.events) << "the script's events, as version 1 recorded them";
}

TEST(JournalVersions, AVersionThisBuildDoesNotKnowIsRefusedByNumber) {
  JournalHeader header;
  header.version = format_version + 1;
  const std::vector<std::uint8_t> bytes = encode_header(header);
  try {
    read_journal(bytes, "future.ssrec");
    FAIL() << "a future version was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("future.ssrec"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("format version " + std::to_string(format_version + 1) + " is not supported"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sks::journal
