// `sketchstage script JOURNAL`: a recorded presentation, its pen strokes at 240 Hz with device
// times that are not the ticks' own, written as an input script that replays to the journal's
// state hash at every tick.

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/input/script.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/sim/track_player.hpp"
#include "game/commands/commands.hpp"
#include "game/session_input.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/presentation_test_support.hpp"
#include "tests/game/script_replay_support.hpp"

namespace sks::game {
namespace {

// Four samples a tick at 240 Hz, each with its own device time.
std::string pen_stroke_at_240_hz(int first_tick, double x0, double y0, double x1, double y1, int samples) {
  std::string text;
  for (int i = 0; i <= samples; ++i) {
    const int tick = first_tick + i / 4;
    const double u = static_cast<double>(i) / samples;
    const char* action = i == 0 ? "down" : (i == samples ? "up" : "move");
    text += "at " + std::to_string(tick) + " pen " + action + " " + std::to_string(x0 + (x1 - x0) * u) + " " +
            std::to_string(y0 + (y1 - y0) * u) + " pressure 0.6 time " + std::to_string(1000.0 * first_tick / 60.0 + 4.1667 * i) + "\n";
  }
  return text;
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ScriptCommand, AJournalBecomesAScriptThatReplaysToTheSameHashAtEveryTick) {
  test::TempDir dir;
  const std::filesystem::path journal = dir / "talk.ssrec", script = dir / "talk.txt";
  Simulation recorded = test::demo_presentation();
  const std::string session = pen_stroke_at_240_hz(10, 700, 300, 500, 310, 40) + pen_stroke_at_240_hz(40, 640, 460, 650, 260, 40) +
                              "at 70 key right time 1180.5\nat 200 end\n";
  test::record_presentation(recorded, test::demo_site_path(), session, journal);

  ScriptOptions options;
  options.journal_path = journal.string();
  options.out_path = script.string();
  ASSERT_EQ(run_script(options), 0);
  const std::string text = file_text(script);
  EXPECT_NE(text.find("# play it: sketchstage present "), std::string::npos) << text.substr(0, 400);

  test::expect_track_replays_journal(load_session_input(journal.string()), input::parse_script(text, script.string(), tick_rate));
}

TEST(ScriptCommand, AScriptIsNotTakenForAJournal) {
  test::TempDir dir;
  const std::filesystem::path path = dir / "already.txt";
  std::ofstream(path) << "at 1 pen down 1 1\nat 2 pen up 1 1\n";
  ScriptOptions options;
  options.journal_path = path.string();
  try {
    run_script(options);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": already an input script, not a journal");
  }
}

}  // namespace
}  // namespace sks::game
