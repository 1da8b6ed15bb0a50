// The live path end to end: `sketchstage draw` in a real window (Xvfb under ctest), driven by real
// X pointer and key events from xdotool. The journal it leaves must hold the drag, the undo and
// the redo, replay to the stroke that was drawn, and verify tick by tick.

#include <csignal>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "components/stroke.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/sim/verify.hpp"
#include "game/session.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/live_window_support.hpp"

namespace sks::game {
namespace {

using test::run;
using test::wait_for;

pid_t start_draw(const std::string& journal) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(SKETCHSTAGE_BINARY, "sketchstage", "draw", "--record", journal.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

TEST(DrawLive, APointerDragUndoAndRedoAreRecordedAndVerify) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run through ctest, which starts Xvfb";
  if (!run("command -v xdotool > /dev/null")) GTEST_SKIP() << "xdotool is not installed (tools/setup-debian.sh installs it)";
  test::TempDir dir;
  const std::string journal_path = (dir / "live.ssrec").string();
  const pid_t pid = start_draw(journal_path);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for("xdotool search --onlyvisible --name 'sketchstage draw' > /dev/null 2>&1", 15))
      << "the draw window did not appear";

  // A left drag from (200, 300) to (320, 330), then Ctrl+Z and Ctrl+Shift+Z.
  ASSERT_TRUE(run("xdotool mousemove --sync 200 300 && sleep 0.1 && xdotool mousedown 1"));
  for (int i = 1; i <= 12; ++i)
    ASSERT_TRUE(run("sleep 0.03 && xdotool mousemove --sync " + std::to_string(200 + 10 * i) + " " +
                    std::to_string(300 + (30 * i) / 12)));
  ASSERT_TRUE(run("sleep 0.1 && xdotool mouseup 1 && sleep 0.2 && xdotool key ctrl+z && sleep 0.2 && "
                  "xdotool key ctrl+shift+z && sleep 0.3"));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "draw did not end cleanly: " << status;

  const journal::JournalContents journal = journal::load_journal(journal_path);
  EXPECT_FALSE(journal.damage.has_value());
  int downs = 0, moves = 0, ups = 0, undo_keys = 0;
  for (const journal::Chunk& chunk : journal.chunks)
    for (const input::InputEvent& e : chunk.events) {
      downs += e.kind == input::EventKind::mouse_down && e.button == 0;
      moves += e.kind == input::EventKind::mouse_move;
      ups += e.kind == input::EventKind::mouse_up && e.button == 0;
      undo_keys += e.kind == input::EventKind::key_down && e.key == 'Z' && (e.mods & input::key_mod::ctrl);
    }
  EXPECT_EQ(downs, 1);
  EXPECT_EQ(ups, 1);
  EXPECT_GE(moves, 10);
  EXPECT_EQ(undo_keys, 2);

  const input::InputTrack track = journal.to_track();
  Simulation replayed = make_drawing_simulation(0);
  TrackPlayer player(replayed, track);
  while (!player.finished()) player.step();
  std::vector<const Stroke*> visible;
  replayed.world().view<const Stroke>().each([&](const Stroke& s) {
    if (!s.hidden) visible.push_back(&s);
  });
  ASSERT_EQ(visible.size(), 1u) << "drawn, undone and redone: one stroke";
  EXPECT_GE(visible[0]->points.size(), 8u);
  EXPECT_NEAR(visible[0]->points.front().position.x, 200.0f, 2.0f);
  EXPECT_NEAR(visible[0]->points.back().position.x, 320.0f, 2.0f);
  EXPECT_NEAR(visible[0]->points.back().position.y, 330.0f, 2.0f);

  Simulation verifier = make_drawing_simulation(journal.header.seed);
  const VerifyReport report = verify_journal(journal, verifier);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  EXPECT_EQ(report.ticks_verified, journal.tick_count());
}

}  // namespace
}  // namespace sks::game
