// `sketchstage gestures draw` end to end in a real window (Xvfb under ctest), driven by xdotool:
// the title asks for each gesture in turn, the strokes drawn become the set's examples, an undone
// stroke is asked for again, and training again from the recorded journal gives the same set.

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "systems/recognition/gesture_set.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/live_window_support.hpp"

namespace sks::game {
namespace {

using test::run;
using test::wait_for;

pid_t start(const std::vector<std::string>& args) { return test::start_sketchstage(SKETCHSTAGE_BINARY, args); }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A drag from (x0, y0) by (dx, dy) in twelve steps.
void drag(int x0, int y0, int dx, int dy) {
  ASSERT_TRUE(run("xdotool mousemove --sync " + std::to_string(x0) + " " + std::to_string(y0) + " && sleep 0.1 && xdotool mousedown 1"));
  for (int i = 1; i <= 12; ++i)
    ASSERT_TRUE(run("sleep 0.02 && xdotool mousemove --sync " + std::to_string(x0 + dx * i / 12) + " " + std::to_string(y0 + dy * i / 12)));
  ASSERT_TRUE(run("sleep 0.1 && xdotool mouseup 1 && sleep 0.2"));
}

// xdotool matches the title as a regular expression: brackets are escaped.
bool title_says(const std::string& words) {
  std::string pattern;
  for (const char c : words) pattern += c == '(' || c == ')' ? std::string("\\\\") + c : std::string(1, c);
  return wait_for("xdotool search --onlyvisible --name \"" + pattern + "\" > /dev/null 2>&1", 5);
}

TEST(GesturesDrawLive, EachGestureIsAskedForAndTheDrawnStrokesTrainTheSet) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run through ctest, which starts Xvfb";
  if (!run("command -v xdotool > /dev/null")) GTEST_SKIP() << "xdotool is not installed (tools/setup-debian.sh installs it)";
  test::TempDir dir;
  const std::string journal = (dir / "gestures.ssrec").string(), set_path = (dir / "set.json").string();
  const pid_t pid = start({"gestures", "draw", "--classes", "right,down", "--per-class", "2", "--out", set_path, "--record", journal});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for("xdotool search --onlyvisible --name 'sketchstage gestures' > /dev/null 2>&1", 15)) << "no window";
  ASSERT_TRUE(title_says("draw 'right' (1 of 2)"));
  drag(200, 200, 240, 0);
  ASSERT_TRUE(title_says("draw 'right' (2 of 2)"));
  drag(200, 300, 240, 0);
  drag(200, 400, 0, 200);  // a down stroke, taken back: it is asked for again
  ASSERT_TRUE(title_says("draw 'down' (2 of 2)"));
  ASSERT_TRUE(run("xdotool key ctrl+z"));
  ASSERT_TRUE(title_says("draw 'down' (1 of 2)"));
  drag(600, 200, 0, 240);
  drag(800, 200, 0, 240);
  ASSERT_TRUE(title_says("all 4 gestures drawn"));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "gestures draw did not end cleanly: " << status;

  const recognition::GestureSet set = recognition::open_gesture_set(set_path);
  ASSERT_EQ(set.class_names, (std::vector<std::string>{"down", "right"}));
  EXPECT_EQ(set.examples[0].size(), 2u);
  EXPECT_EQ(set.examples[1].size(), 2u);
  for (const auto& down : set.examples[0]) EXPECT_GT(down.back().y - down.front().y, 150.0) << "the undone stroke is not an example";
  const recognition::Recognition r =
      recognition::recognize(set.recognizer, {{500, 100, 0}, {502, 150, 40}, {501, 220, 80}, {500, 300, 120}}, recognition::RecognizerKind::combined);
  EXPECT_EQ(set.class_names[r.best], "down");

  const std::string again = (dir / "again.json").string();
  ASSERT_TRUE(run(std::string(SKETCHSTAGE_BINARY) + " gestures train --data " + journal + " --classes right,down --per-class 2 --out " +
                  again + " > /dev/null"));
  EXPECT_EQ(read_text(again), read_text(set_path)) << "the journal trains the same set";
}

}  // namespace
}  // namespace sks::game
