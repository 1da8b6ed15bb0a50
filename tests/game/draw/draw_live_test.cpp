// The live path end to end: `sketchstage draw` in a real window (Xvfb under ctest), driven by real
// X pointer and key events from xdotool. The journal it leaves must hold the drag, the undo and
// the redo, replay to the stroke that was drawn, and verify tick by tick.

#include <csignal>
#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "components/stroke.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/sim/verify.hpp"
#include "game/draw/drawing_session.hpp"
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

// `sketchstage draw` whose files may not grow past `max_file_bytes` (a disk that fills while it
// records), its stderr in `log`.
pid_t start_draw_on_a_small_disk(const std::string& journal, rlim_t max_file_bytes, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit small{max_file_bytes, max_file_bytes};
    ::setrlimit(RLIMIT_FSIZE, &small);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDERR_FILENO);
    ::execl(SKETCHSTAGE_BINARY, "sketchstage", "draw", "--record", journal.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DrawLive, ADiskThatFillsStopsTheRecordingNotTheSession) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run through ctest, which starts Xvfb";
  if (!run("command -v xdotool > /dev/null")) GTEST_SKIP() << "xdotool is not installed (tools/setup-debian.sh installs it)";
  test::TempDir dir;
  const std::string journal_path = (dir / "full.ssrec").string();
  const std::string log = (dir / "stderr.txt").string();
  const pid_t pid = start_draw_on_a_small_disk(journal_path, 6000, log);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for("xdotool search --onlyvisible --name 'sketchstage draw' > /dev/null 2>&1", 15))
      << "the draw window did not appear";
  // Strokes until the journal's file reaches the limit (about 6 KB: a few seconds of ticks).
  bool stopped = false;
  for (int stroke = 0; stroke < 60 && !stopped; ++stroke) {
    ASSERT_TRUE(test::drag_vertically(300 + 5 * stroke, 200, 400, 8, 0.02));
    stopped = file_text(log).find("recording stopped: ") != std::string::npos;
  }
  ASSERT_TRUE(stopped) << file_text(log);
  // The session goes on: the window still takes a stroke and ends cleanly when asked.
  ASSERT_TRUE(test::drag_vertically(700, 200, 400, 8, 0.02));
  ASSERT_TRUE(run("sleep 0.3"));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "draw did not go on to a clean end: " << status;
  const std::string said = file_text(log);
  EXPECT_NE(said.find("recording stopped: " + journal_path + ": cannot write the journal: File too large; ticks 0.."), std::string::npos)
      << said;
  EXPECT_NE(said.find(" are in it, intact; the session goes on unrecorded"), std::string::npos) << said;
  // What the journal holds is intact and verifies.
  const journal::JournalContents journal = journal::load_journal(journal_path);
  ASSERT_GT(journal.tick_count(), 0u);
  Simulation verifier = make_drawing_simulation(journal.header.seed);
  const VerifyReport report = verify_journal(journal, verifier);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  EXPECT_EQ(report.ticks_verified, journal.tick_count());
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
