#include "game/studio/studio_start.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "game/session_input.hpp"
#include "systems/studio/initial_shape.hpp"
#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::game {
namespace {

Skeleton two_bars() {
  Skeleton s;
  s.nodes = {{{300, 300}, 40}, {{700, 300}, 40}, {{500, 500}, 30}};
  s.edges = {{0, 1, 0}, {1, 2, -1}};
  return s;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(StudioStart, ANewSessionStartsFromTheOvalAndWritesNoCopy) {
  test::TempDir dir;
  const journal::JournalHeader header = make_studio_header("live", dir / "s.ssrec", std::nullopt);
  EXPECT_EQ(header.mode, "studio");
  EXPECT_TRUE(header.scene.empty());
  EXPECT_FALSE(std::filesystem::exists(start_document_path(dir / "s.ssrec")));
  const Skeleton start = studio_start_skeleton(header, dir / "s.ssrec");
  EXPECT_EQ(start.nodes.size(), contour::initial_skeleton().nodes.size());
}

TEST(StudioStart, AnOpenedDocumentTravelsBesideTheJournal) {
  test::TempDir dir;
  const journal::JournalHeader header = make_studio_header("live", dir / "s.ssrec", two_bars());
  EXPECT_EQ(header.scene, "s.ssrec.start.json") << "named relative to the journal, so the two move together";
  const Skeleton start = studio_start_skeleton(header, dir / "s.ssrec");
  ASSERT_EQ(start.nodes.size(), 3u);
  EXPECT_EQ(start.edges[1].rank, -1);
  EXPECT_EQ(start.nodes[2].weight, 30.0f);
}

TEST(StudioStart, AMissingOrChangedCopyIsRefusedByName) {
  test::TempDir dir;
  const journal::JournalHeader header = make_studio_header("live", dir / "s.ssrec", two_bars());
  std::ofstream(start_document_path(dir / "s.ssrec"), std::ios::app) << " ";
  EXPECT_NE(message_of([&] { studio_start_skeleton(header, dir / "s.ssrec"); }).find("has changed since"), std::string::npos);
  std::filesystem::remove(start_document_path(dir / "s.ssrec"));
  const std::string missing = message_of([&] { studio_start_skeleton(header, dir / "s.ssrec"); });
  EXPECT_NE(missing.find("s.ssrec.start.json"), std::string::npos) << missing;
  EXPECT_NE(missing.find("missing"), std::string::npos) << missing;
}

TEST(StudioStart, AJournalOfAnUnknownModeIsRefused) {
  SessionInput input;
  input.path = "future.ssrec";
  input.journal.emplace();
  input.journal->header.mode = "hologram";
  const std::string message = message_of([&] { make_session_simulation(input); });
  EXPECT_NE(message.find("future.ssrec"), std::string::npos) << message;
  EXPECT_NE(message.find("hologram"), std::string::npos) << message;
}

}  // namespace
}  // namespace sks::game
