// The live loop on a slow machine: `sketchstage present` in a real window (Xvfb under ctest)
// whose every frame is made 250 ms slower (4 frames a second), driven by real X pointer events
// from xdotool. Each stroke gets the gesture it gets at full speed, because every event carries
// the X server's time and each of the 15 ticks a frame runs takes the events of its own
// sixtieth of a second; and the simulation keeps 60 ticks a wall-clock second. The journal,
// written as a script by `sketchstage script`, replays to its hash at every tick.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "components/presentation_mode.hpp"
#include "engine/input/quantize.hpp"
#include "engine/input/script.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/sim/verify.hpp"
#include "game/session_input.hpp"
#include "systems/recognition/stroke_timing.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/live_window_support.hpp"
#include "tests/game/script_replay_support.hpp"

namespace sks::game {
namespace {

using test::run;
using test::skip_without_display;
using test::wait_exit;
using test::wait_for;

const std::string site = std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scenes/demo_site.gltf";
constexpr double pi = 3.14159265358979323846;

using ScreenPath = std::vector<std::pair<int, int>>;

ScreenPath line(int x0, int y0, int x1, int y1, int steps = 24) {
  ScreenPath p;
  for (int i = 0; i <= steps; ++i) p.emplace_back(x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps);
  return p;
}

ScreenPath circle(int cx, int cy, int r, bool clockwise, int steps = 36) {
  ScreenPath p;
  const double sign = clockwise ? 1.0 : -1.0;
  for (int i = 0; i <= steps; ++i) {
    const double a = 2.1 * pi * i / steps;
    p.emplace_back(cx + static_cast<int>(std::lround(sign * r * std::sin(a))), cy - static_cast<int>(std::lround(r * std::cos(a))));
  }
  return p;
}

// One xdotool run per stroke, so the pauses between moves are the hand's, not a shell's start-up.
bool draw(const ScreenPath& path, double pause_seconds) {
  std::string command = "xdotool mousemove --sync " + std::to_string(path[0].first) + " " + std::to_string(path[0].second) + " mousedown 1";
  for (std::size_t i = 1; i < path.size(); ++i)
    command += " sleep " + std::to_string(pause_seconds) + " mousemove " + std::to_string(path[i].first) + " " + std::to_string(path[i].second);
  return run(command + " sleep " + std::to_string(pause_seconds) + " mouseup 1");
}

struct Drawn {
  std::vector<std::string> gestures;  // per stroke: its gesture, or "rejected (nearest)"
  double ticks_per_second = 0.0;      // between the first press and the last release
  std::size_t strokes_with_true_times = 0;  // whose samples are not in bursts stamped when polled
  std::size_t most_samples_in_a_tick = 0;   // of a stroke
};

// The journal's mouse strokes as the recognizer sees their samples.
void measure_strokes(const journal::JournalContents& journal, Drawn& drawn) {
  recognition::StrokePoints points;
  std::uint32_t tick = 0;
  std::size_t in_tick = 0;
  bool down = false;
  for (const journal::Chunk& chunk : journal.chunks)
    for (const input::InputEvent& e : chunk.events) {
      if (e.kind == input::EventKind::mouse_down) {
        down = true;
        points.clear();
      }
      if (!down || !input::is_mouse(e.kind)) continue;
      in_tick = e.tick == tick ? in_tick + 1 : 1;
      tick = e.tick;
      drawn.most_samples_in_a_tick = std::max(drawn.most_samples_in_a_tick, in_tick);
      points.push_back({input::position_pixels(e.x), input::position_pixels(e.y), static_cast<double>(e.time_us) / 1000.0});
      if (e.kind != input::EventKind::mouse_up) continue;
      down = false;
      drawn.strokes_with_true_times += recognition::timing_is_trustworthy(points) ? 1 : 0;
    }
}

// Replays the journal and notes each stroke's outcome as the presentation took it.
Drawn replayed(const std::string& journal_path) {
  const SessionInput input = load_session_input(journal_path);
  Simulation replay = make_session_simulation(input);
  const VerifyReport report = verify_journal(*input.journal, replay);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  Simulation stepped = make_session_simulation(input);
  TrackPlayer player(stepped, input.track);
  Drawn drawn;
  std::uint32_t done = 0;
  while (!player.finished()) {
    player.step();
    const PresentationMode* mode = stepped.world().read_singleton<PresentationMode>();
    if (mode == nullptr || mode->strokes_done == done) continue;
    done = mode->strokes_done;
    drawn.gestures.push_back(mode->last_accepted ? mode->last_gesture : "rejected (" + mode->last_gesture + ")");
  }
  const input::InputEvent* first = nullptr;
  const input::InputEvent* last = nullptr;
  for (const journal::Chunk& chunk : input.journal->chunks)
    for (const input::InputEvent& e : chunk.events) {
      if (e.kind == input::EventKind::mouse_down && first == nullptr) first = &e;
      if (e.kind == input::EventKind::mouse_up) last = &e;
    }
  if (first != nullptr && last != nullptr && last->time_us > first->time_us)
    drawn.ticks_per_second = (last->tick - first->tick) / (static_cast<double>(last->time_us - first->time_us) * 1e-6);
  measure_strokes(*input.journal, drawn);
  return drawn;
}

// `sketchstage script` of the journal replays to the journal's hash at every tick.
void expect_script_replays(const std::string& journal_path, const std::string& script_path) {
  ASSERT_TRUE(run(std::string(SKETCHSTAGE_BINARY) + " script " + journal_path + " --out " + script_path + " > /dev/null"));
  test::expect_track_replays_journal(load_session_input(journal_path), input::load_script(script_path));
}

const std::vector<std::pair<std::string, ScreenPath>>& strokes() {
  static const std::vector<std::pair<std::string, ScreenPath>> list = {
      {"left", line(760, 300, 540, 310)},
      {"right", line(520, 330, 740, 320)},
      {"up", line(640, 460, 650, 260)},
      {"down", line(620, 240, 610, 440)},
      {"circle_clockwise", circle(640, 360, 100, true)},
  };
  return list;
}

Drawn present_and_draw(const test::TempDir& dir, const std::string& name, std::uint32_t frame_delay_ms) {
  SCOPED_TRACE(name);
  const std::string journal = (dir / (name + ".ssrec")).string();
  std::vector<std::string> args{"present", site, "--record", journal};
  if (frame_delay_ms > 0) args.insert(args.end(), {"--frame-delay-ms", std::to_string(frame_delay_ms)});
  const pid_t pid = test::start_sketchstage(SKETCHSTAGE_BINARY, args, dir.path().string());
  EXPECT_GT(pid, 0);
  EXPECT_TRUE(wait_for("xdotool search --onlyvisible --name 'sketchstage present' > /dev/null 2>&1", 15));
  run("sleep 1");
  for (const auto& [gesture, path] : strokes()) {
    EXPECT_TRUE(draw(path, 0.025)) << gesture;
    run("sleep 0.6");
  }
  run("sleep 1");
  EXPECT_EQ(::kill(pid, SIGINT), 0);
  EXPECT_EQ(wait_exit(pid), 0) << "present did not end cleanly";
  expect_script_replays(journal, (dir / (name + ".txt")).string());
  return replayed(journal);
}

TEST(LiveLoopWindow, StrokesInAWindowOfFourFramesASecondGetTheirGesturesAndTimeKeepsItsPace) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  test::TempDir dir;
  std::vector<std::string> expected;
  for (const auto& [gesture, path] : strokes()) expected.push_back(gesture);

  const Drawn full_speed = present_and_draw(dir, "full-speed", 0);
  EXPECT_EQ(full_speed.gestures, expected) << "at full speed";
  const Drawn slow = present_and_draw(dir, "slow", 250);
  EXPECT_EQ(slow.gestures, full_speed.gestures) << "at 4 frames a second, as at full speed";
  std::printf("ticks per wall-clock second while drawing: %.1f at full speed, %.1f at 4 frames a second\n",
              full_speed.ticks_per_second, slow.ticks_per_second);
  EXPECT_GE(full_speed.ticks_per_second, 57.0);
  EXPECT_GE(slow.ticks_per_second, 57.0) << "catch-up runs every tick that is due";
  EXPECT_EQ(slow.strokes_with_true_times, strokes().size()) << "each sample has the X server's time, not the time it was polled";
  EXPECT_LE(slow.most_samples_in_a_tick, 3u) << "a frame's burst of events is spread over the ticks they happened in";
}

// kill -9 at 4 frames a second loses at most about a second: the journal is written out at least
// once a wall-clock second, and catch-up keeps the ticks at the wall clock's pace.
TEST(LiveLoopWindow, AKillAtFourFramesASecondLosesAtMostASecond) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  test::TempDir dir;
  const std::string journal = (dir / "killed.ssrec").string();
  const pid_t pid =
      test::start_sketchstage(SKETCHSTAGE_BINARY, {"present", site, "--record", journal, "--frame-delay-ms", "250"}, dir.path().string());
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for("xdotool search --onlyvisible --name 'sketchstage present' > /dev/null 2>&1", 15));
  run("sleep 1");
  ASSERT_TRUE(draw(line(760, 300, 540, 310), 0.025));
  const auto released = std::chrono::steady_clock::now();
  run("sleep 2.5");
  const double after_release = std::chrono::duration<double>(std::chrono::steady_clock::now() - released).count();
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  ASSERT_EQ(wait_exit(pid), 128 + SIGKILL);

  const journal::JournalContents contents = journal::load_journal(journal);
  std::uint32_t release_tick = 0;
  for (const journal::Chunk& chunk : contents.chunks)
    for (const input::InputEvent& e : chunk.events)
      if (e.kind == input::EventKind::mouse_up) release_tick = e.tick;
  ASSERT_GT(release_tick, 0u) << "the stroke is in the journal";
  const double kept_after_release = static_cast<double>(contents.tick_count() - release_tick) / 60.0;
  std::printf("killed %.2f s after the release; the journal keeps %.2f s of it\n", after_release, kept_after_release);
  // A second for the flush, a quarter for the frame the release waited in, and the X round trip.
  EXPECT_GE(kept_after_release, after_release - 1.0 - 0.25 - 0.15);
}

}  // namespace
}  // namespace sks::game
