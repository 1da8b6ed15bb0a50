// The studio window end to end: `sketchstage studio` in a real window (Xvfb under ctest), driven by
// real X pointer and key events from xdotool. A stroke from inside the oval grows it, D and Ctrl+S
// reach the session, and the journal verifies; a session killed mid-work is found unfinished and
// recovered from its journal.

#include <csignal>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "components/skeleton.hpp"
#include "components/studio_view.hpp"
#include "engine/sim/verify.hpp"
#include "game/session_input.hpp"
#include "game/unfinished_sessions.hpp"
#include "systems/studio/contour_document.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/live_window_support.hpp"

namespace sks::game {
namespace {

using test::run;
using test::skip_without_display;
using test::wait_exit;
using test::wait_for;

// `sketchstage studio ARGS...` with its user data in `data_home`.
pid_t start_studio(const std::string& data_home, std::vector<std::string> args) {
  args.insert(args.begin(), "studio");
  return test::start_sketchstage(SKETCHSTAGE_BINARY, args, data_home);
}

// Drags from inside the oval (640, 330) straight up out of it, to (640, 150).
void drag_up_out_of_the_oval() {
  ASSERT_TRUE(test::drag_vertically(640, 330, 150, 12, 0.03));
  ASSERT_TRUE(run("sleep 0.3"));
}

TEST(StudioWindow, AStrokeGrowsTheShapeCtrlSSavesAndTheJournalVerifies) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  test::TempDir dir;
  const std::string document = (dir / "shape.json").string();
  const std::string journal = (dir / "studio.ssrec").string();
  const pid_t pid = start_studio(dir.path().string(), {document, "--record", journal});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for("xdotool search --onlyvisible --name 'sketchstage studio' > /dev/null 2>&1", 15))
      << "the studio window did not appear";
  drag_up_out_of_the_oval();
  ASSERT_TRUE(run("xdotool key d && sleep 0.2 && xdotool key ctrl+s && sleep 0.3"));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  ASSERT_EQ(wait_exit(pid), 0) << "studio did not end cleanly";

  const contour::ContourDocument saved = contour::open_document(document);
  EXPECT_GE(saved.skeleton.nodes.size(), 4u) << "the oval's two nodes and the branch";
  float top = 720.0f;
  for (const ContourLoop& loop : saved.contour.loops)
    for (const glm::vec2 p : loop.points) top = std::min(top, p.y);
  EXPECT_LT(top, 220.0f) << "the oval's top was at 270: the branch grew up towards the pen";

  const SessionInput input = load_session_input(journal);
  ASSERT_TRUE(input.journal.has_value());
  EXPECT_EQ(input.journal->header.mode, "studio");
  Simulation verifier = make_session_simulation(input);
  const VerifyReport report = verify_journal(*input.journal, verifier);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  EXPECT_EQ(report.ticks_verified, input.journal->tick_count());
  EXPECT_TRUE(verifier.world().read_singleton<StudioView>()->show_skeleton) << "D was pressed once";
  EXPECT_FALSE(std::filesystem::exists(marker_path(journal))) << "a closed session leaves no marker";
}

TEST(StudioWindow, AKilledSessionIsOfferedAndRecoveredFromItsJournal) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  test::TempDir dir;
  const pid_t pid = start_studio(dir.path().string(), {});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for("xdotool search --onlyvisible --name 'sketchstage studio' > /dev/null 2>&1", 15));
  drag_up_out_of_the_oval();
  const std::filesystem::path sessions = dir / "sketchstage" / "sessions";
  EXPECT_TRUE(find_unfinished_sessions(sessions).empty()) << "a running session is not unfinished";
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  ASSERT_EQ(wait_exit(pid), 128 + SIGKILL);

  const std::vector<std::filesystem::path> unfinished = find_unfinished_sessions(sessions);
  ASSERT_EQ(unfinished.size(), 1u) << "the killed session left its marker";
  const std::string journal = unfinished.front().string();

  // Started again without a terminal, the studio names the journal and the way to recover it.
  const std::string offer = (dir / "offer.txt").string();
  run("XDG_DATA_HOME=" + dir.path().string() + " DISPLAY= " + SKETCHSTAGE_BINARY + " studio < /dev/null 2> " + offer);
  EXPECT_TRUE(run("grep -q -- '--recover " + journal + "' " + offer)) << "no recovery offer in " << offer;

  const std::string recovered = (dir / "recovered.json").string();
  ASSERT_TRUE(run(std::string(SKETCHSTAGE_BINARY) + " studio --recover " + journal + " --headless --save " + recovered +
                  " > /dev/null 2>&1"));
  const contour::ContourDocument document = contour::open_document(recovered);
  EXPECT_GE(document.skeleton.nodes.size(), 4u) << "the stroke finished before the kill is back";
  EXPECT_TRUE(find_unfinished_sessions(sessions).empty()) << "a recovered session is not offered again";

  // Recovered in the window, the session goes on in a copy of the journal that verifies whole.
  const pid_t again = start_studio(dir.path().string(), {"--recover", journal});
  ASSERT_TRUE(wait_for("xdotool search --onlyvisible --name 'sketchstage studio' > /dev/null 2>&1", 15));
  ASSERT_TRUE(run("sleep 0.3 && xdotool key d && sleep 0.3"));
  ASSERT_EQ(::kill(again, SIGINT), 0);
  ASSERT_EQ(wait_exit(again), 0);
  std::filesystem::path continued = unfinished.front();
  continued.replace_filename(unfinished.front().stem().string() + "-recovered.ssrec");
  const SessionInput input = load_session_input(continued.string());
  ASSERT_TRUE(input.journal.has_value());
  EXPECT_FALSE(input.journal->damage.has_value());
  Simulation verifier = make_session_simulation(input);
  const VerifyReport report = verify_journal(*input.journal, verifier);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  EXPECT_GE(verifier.world().read_singleton<Skeleton>()->nodes.size(), 4u);
  EXPECT_TRUE(verifier.world().read_singleton<StudioView>()->show_skeleton) << "the key pressed after recovery";
}

}  // namespace
}  // namespace sks::game
