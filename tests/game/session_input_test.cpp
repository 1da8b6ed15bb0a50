#include "game/session_input.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "components/stroke.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/sim/verify.hpp"
#include "game/recording.hpp"
#include "game/draw/drawing_session.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/game_test_support.hpp"
#include "tests/support/hid_corpus.hpp"

namespace sks::game {
namespace {

struct StrokeStats {
  std::size_t strokes = 0;
  std::size_t points = 0;
  float min_pressure = 1.0f;
  float max_pressure = 0.0f;
  bool tilted = false;
};

StrokeStats draw(const input::InputTrack& track) {
  Simulation sim = make_drawing_simulation(0);
  TrackPlayer player(sim, track);
  while (!player.finished()) player.step();
  StrokeStats stats;
  sim.world().view<Stroke>().each([&](ecs::Entity, const Stroke& s) {
    if (s.kind != StrokeKind::ink || !s.finished) return;
    ++stats.strokes;
    for (const StrokePoint& p : s.points) {
      ++stats.points;
      stats.min_pressure = std::min(stats.min_pressure, p.pressure);
      stats.max_pressure = std::max(stats.max_pressure, p.pressure);
      EXPECT_GE(p.position.x, 0.0f);
      EXPECT_LE(p.position.x, 1280.0f);
      EXPECT_GE(p.position.y, 0.0f);
      EXPECT_LE(p.position.y, 720.0f);
      if (p.tilt.x != 0.0f || p.tilt.y != 0.0f) stats.tilted = true;
    }
  });
  return stats;
}

TEST(SessionInput, ACaptureIsToldFromAScriptAndAJournal) {
  test::TempDir dir;
  const auto capture = dir / "pen.hid";
  // The pen as an absolute mouse (report 9: buttons, X/Y 0..32767, pressure 0..1023): a short stroke.
  std::ofstream(capture) << "# made up\nN: tablet\nI: 3 1234 5678\n"
                            "R: 62 05 01 09 02 a1 01 85 09 09 01 a1 00 05 09 19 01 29 03 15 00 25 01 95 03 75 01 81 02 95 05 "
                            "81 01 05 01 09 30 09 31 26 ff 7f 95 02 75 10 81 02 05 0d 09 30 26 ff 03 95 01 75 10 81 02 c0 c0\n"
                            "E: 000000.100000 8 09 01 00 40 00 40 00 02\nE: 000000.120000 8 09 01 00 48 00 40 00 03\n"
                            "E: 000000.140000 8 09 00 00 50 00 40 00 00\n";
  const SessionInput input = load_session_input(capture.string());
  ASSERT_TRUE(input.capture.has_value());
  EXPECT_EQ(input.capture->pen_reports, 3u);
  EXPECT_FALSE(input.journal.has_value());
  ASSERT_EQ(input.track.events.size(), 4u);  // down, move, up; the silence after ends the stay
  EXPECT_EQ(input.track.events[0].kind, input::EventKind::pen_down);
  EXPECT_EQ(input.track.events[0].tick, 6u);
  EXPECT_EQ(draw(input.track).strokes, 1u);

  EXPECT_FALSE(load_session_input(test::demo_script_path()).capture.has_value());
  EXPECT_THROW(load_capture_input(test::demo_script_path()), std::runtime_error);
}

// A file named .ssrec is a journal: a damaged magic is named as one, not read as a script's words.
TEST(SessionInput, ASsrecFileWithABadMagicIsRefusedAsAJournal) {
  test::TempDir dir;
  const auto path = dir / "s.ssrec";
  std::ofstream(path) << "at 1 pen down 10 10\n";
  try {
    load_session_input(path.string());
    FAIL() << "read as a script";
  } catch (const journal::JournalError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": unreadable journal header at byte 0: not a sketchstage journal (bad magic)");
  }
}

// The acceptance test: a real recorded stroke, replayed into a session, gives strokes with
// varying pressure, and its journal verifies bit for bit.
TEST(SessionInput, RealCapturesDrawStrokesWithPressureAndTheirJournalsVerify) {
  if (test::hid_corpus_files().empty()) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  test::TempDir dir;
  // Huion HS610 in its full-resolution mode (tilt), and an XP-Pen that sends the pen as a mouse.
  for (const char* name : {"uclogic_v2_Huion_HS610_if0.hid", "digimend_XP-Pen_G430_if0.hid"}) {
    SCOPED_TRACE(name);
    const std::string path = (test::hid_corpus_dir() / name).string();
    const SessionInput input = load_session_input(path);
    ASSERT_TRUE(input.capture.has_value());
    const StrokeStats stats = draw(input.track);
    EXPECT_GT(stats.strokes, 3u);
    EXPECT_GT(stats.points, 100u);
    EXPECT_GE(stats.min_pressure, 0.0f);
    EXPECT_LE(stats.max_pressure, 1.0f);
    EXPECT_GT(stats.max_pressure - stats.min_pressure, 0.3f) << "pressure varies along the strokes";

    const auto journal_path = dir / (std::string(name) + ".ssrec");
    const RecordingSummary summary = record_track(input.track, path, journal_path.string());
    const journal::JournalContents journal = journal::load_journal(journal_path);
    Simulation sim = make_session_simulation(load_session_input(journal_path.string()));
    const VerifyReport report = verify_journal(journal, sim);
    EXPECT_FALSE(report.divergence.has_value());
    EXPECT_EQ(report.ticks_verified, input.track.tick_count);
    EXPECT_EQ(report.final_hash, summary.final_hash);
    EXPECT_EQ(journal.to_track().events, input.track.events) << "the journal holds the mapped events exactly";
  }
}

TEST(SessionInput, TheHs610CaptureKeepsItsTilt) {
  const std::filesystem::path path = test::hid_corpus_dir() / "uclogic_v2_Huion_HS610_if0.hid";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  EXPECT_TRUE(draw(load_session_input(path.string()).track).tilted);
}

}  // namespace
}  // namespace sks::game
