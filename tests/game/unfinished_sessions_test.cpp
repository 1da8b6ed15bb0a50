#include "game/unfinished_sessions.hpp"

#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::game {
namespace {

void touch(const std::filesystem::path& path, const std::string& text = "") { std::ofstream(path) << text; }

TEST(UnfinishedSessions, AMarkerLivesAsLongAsItsSession) {
  test::TempDir dir;
  touch(dir / "a.ssrec");
  {
    const OpenSessionMarker marker(dir / "a.ssrec");
    EXPECT_TRUE(std::filesystem::exists(marker_path(dir / "a.ssrec")));
  }
  EXPECT_FALSE(std::filesystem::exists(marker_path(dir / "a.ssrec")));
}

TEST(UnfinishedSessions, MarkersWhoseProcessIsGoneAreFoundWithTheirJournals) {
  test::TempDir dir;
  touch(dir / "crashed.ssrec");
  touch(marker_path(dir / "crashed.ssrec"), "999999999\n");  // beyond any pid_max
  touch(marker_path(dir / "no-journal.ssrec"), "999999999\n");
  touch(dir / "closed.ssrec");
  const std::vector<std::filesystem::path> found = find_unfinished_sessions(dir.path());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], dir / "crashed.ssrec");
  dismiss_unfinished_session(dir / "crashed.ssrec");
  EXPECT_TRUE(std::filesystem::exists(dir / "crashed.ssrec")) << "the journal stays";
  EXPECT_TRUE(find_unfinished_sessions(dir.path()).empty());
  EXPECT_TRUE(find_unfinished_sessions(dir / "missing-folder").empty());
}

TEST(UnfinishedSessions, AProcessIdReusedByAnotherProgramCountsAsGone) {
  // This test binary is alive but not sketchstage: a crashed session's id taken over by it.
  // (A live sketchstage is not offered: the studio window test checks that.)
  test::TempDir dir;
  touch(dir / "reused.ssrec");
  touch(marker_path(dir / "reused.ssrec"), std::to_string(::getpid()) + "\n");
  EXPECT_EQ(find_unfinished_sessions(dir.path()).size(), 1u);
}

}  // namespace
}  // namespace sks::game
