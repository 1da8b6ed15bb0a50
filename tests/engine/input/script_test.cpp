#include "engine/input/script.hpp"

#include <gtest/gtest.h>

#include "engine/input/keys.hpp"
#include "engine/input/quantize.hpp"

namespace sks::input {
namespace {

TEST(Script, TheIssuesExampleLinesParseExactly) {
  const InputTrack track = parse_script(
      "# comment\n"
      "at 12 pen down 640 360 pressure 0.8\n"
      "at 13 pen move 650 362 pressure 0.75 tilt 10 -5\n"
      "at 40 pen up 700 380\n"
      "at 50 key Z ctrl\n"
      "at 60 mouse down 100 100 left\n",
      "example.txt");
  ASSERT_EQ(track.events.size(), 6u);
  EXPECT_EQ(track.tick_count, 61u);

  const InputEvent& down = track.events[0];
  EXPECT_EQ(down.tick, 12u);
  EXPECT_EQ(down.kind, EventKind::pen_down);
  EXPECT_EQ(down.x, 640 * 256);
  EXPECT_EQ(down.y, 360 * 256);
  EXPECT_EQ(down.pressure, quantize_pressure(0.8));
  EXPECT_EQ(down.pen_flags, pen_flag::tip | pen_flag::in_range);
  EXPECT_EQ(down.time_us, 200000u) << "tick 12 at 60 Hz";

  const InputEvent& move = track.events[1];
  EXPECT_EQ(move.kind, EventKind::pen_move);
  EXPECT_EQ(move.pressure, quantize_pressure(0.75));
  EXPECT_EQ(move.tilt_x, 1000);
  EXPECT_EQ(move.tilt_y, -500);

  const InputEvent& up = track.events[2];
  EXPECT_EQ(up.kind, EventKind::pen_up);
  EXPECT_EQ(up.pressure, 0);
  EXPECT_EQ(up.pen_flags, pen_flag::in_range);
  EXPECT_EQ(up.tilt_x, 1000) << "tilt carries over from the previous pen line";

  EXPECT_EQ(track.events[3].kind, EventKind::key_down);
  EXPECT_EQ(track.events[3].key, 'Z');
  EXPECT_EQ(track.events[3].mods, key_mod::ctrl);
  EXPECT_EQ(track.events[4].kind, EventKind::key_up);
  EXPECT_EQ(track.events[4].tick, 50u);

  EXPECT_EQ(track.events[5].kind, EventKind::mouse_down);
  EXPECT_EQ(track.events[5].button, static_cast<std::uint8_t>(MouseButton::left));
}

TEST(Script, SeveralEventsInOneTickKeepFileOrder) {
  const InputTrack track = parse_script("at 3 key down A\nat 3 key down B shift\nat 3 key up A\n", "s");
  ASSERT_EQ(track.events.size(), 3u);
  EXPECT_EQ(track.events[0].key, 'A');
  EXPECT_EQ(track.events[1].key, 'B');
  EXPECT_EQ(track.events[1].mods, key_mod::shift);
  EXPECT_EQ(track.events[2].kind, EventKind::key_up);
}

TEST(Script, OtherDevicesAndOptions) {
  const InputTrack track = parse_script(
      "at 0 window resize 1920 1080\n"
      "at 1 scroll 0 -1.5\n"
      "at 2 pen down 10 10 eraser time 33.5  # trailing comment\n"
      "at 3 pen move 12 10\n"
      "at 4 pen up 12 10\n"
      "at 5 pen hover 1 1 barrel barrel2\n"
      "at 6 pen leave\n"
      "at 7 mouse up 1 2 right ctrl alt\n"
      "at 8 key up\n"
      "at 100 end\n",
      "s");
  ASSERT_EQ(track.events.size(), 10u);
  EXPECT_EQ(track.tick_count, 101u);
  EXPECT_EQ(track.events[0].x, 1920);
  EXPECT_EQ(track.events[1].y, quantize_scroll(-1.5));
  EXPECT_EQ(track.events[2].time_us, 33500u);
  EXPECT_TRUE(track.events[3].pen_flags & pen_flag::eraser) << "the eraser holds for the whole stroke";
  EXPECT_TRUE(track.events[4].pen_flags & pen_flag::eraser);
  EXPECT_EQ(track.events[5].pen_flags, pen_flag::in_range | pen_flag::barrel | pen_flag::barrel2);
  EXPECT_EQ(track.events[6].kind, EventKind::pen_leave);
  EXPECT_EQ(track.events[7].mods, key_mod::ctrl | key_mod::alt);
  EXPECT_EQ(track.events[8].key, key::up) << "`key up` alone presses the up arrow";
}

void expect_error(const std::string& script, const std::string& fragment) {
  try {
    parse_script(script, "bad.txt");
    FAIL() << "expected an error for: " << script;
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Script, ErrorsNameTheFileLineAndFault) {
  expect_error("at 1 pen down 1 1\nat x pen up 1 1\n", "bad.txt:2:");
  expect_error("at 1 pen down 1 1\nat x pen up 1 1\n", "'x' is not a tick number");
  expect_error("at 5 key A\nat 4 key B\n", "tick 4 comes before tick 5");
  expect_error("at 1 pen sideways 1 1\n", "unknown pen action 'sideways'");
  expect_error("at 1 pen down 1\n", "expected y in pixels");
  expect_error("at 1 pen down 1 1 pressure 1.5\n", "outside");
  expect_error("at 1 pen down nan 1\n", "is not a number");
  expect_error("at 1 key NOPE\n", "unknown key 'NOPE'");
  expect_error("at 1 mouse down 1 1 left extra\n", "unknown mouse option 'extra'");
  expect_error("pen down 1 1\n", "expected 'at'");
  expect_error("at 9 end\nat 10 key A\n", "after the script's `end`");
  expect_error(std::string("at 1 key A\0", 11), "NUL");
}

TEST(Script, ABinaryFileGetsAShortPrintableMessage) {
  expect_error("at 1 pen down 1 1 pressure 1.5\n", "bad.txt:1: '1.5' is outside 0 to 1 (pressure 0..1)");
  expect_error(std::string("pen\x1b[2J\xff ") + std::string(100, 'z') + "\n", "bad.txt:1: expected 'at', found 'pen\\x1b[2J\\xff'");
  expect_error(std::string(100, 'z') + "\n", "found '" + std::string(40, 'z') + "...'");
  // The NUL is refused first, wherever it is, before a line of binary words.
  expect_error(std::string("\x89PNG\r\n\x1a\n\0\0", 10), "bad.txt:3: a NUL byte: this is not a text script");
}

TEST(Script, EmptyAndCommentOnlyScriptsHaveNoTicks) {
  EXPECT_EQ(parse_script("", "s").tick_count, 0u);
  EXPECT_EQ(parse_script("# only\n\n   \n", "s").events.size(), 0u);
}

TEST(Script, LfCrlfAndLoneCrLineEndsReadTheSame) {
  const std::string lines[] = {"# a pen stroke", "at 1 pen down 10 10 pressure 0.5", "", "at 2 pen move 20 20", "at 3 pen up 20 20"};
  std::string lf, crlf, cr;
  for (const std::string& line : lines) {
    lf += line + "\n";
    crlf += line + "\r\n";
    cr += line + "\r";
  }
  const InputTrack by_lf = parse_script(lf, "s");
  ASSERT_EQ(by_lf.events.size(), 3u);
  EXPECT_EQ(parse_script(crlf, "s").events, by_lf.events);
  EXPECT_EQ(parse_script(cr, "s").events, by_lf.events);
  EXPECT_EQ(parse_script(cr, "s").tick_count, by_lf.tick_count);
  // A fault is on the same line number whichever the line ends.
  expect_error("at 1 key A\r\rat x key B\r", "bad.txt:3:");
  expect_error("at 1 key A\r\n\r\nat x key B\r\n", "bad.txt:3:");
}

TEST(Script, ATickPastTheLongestSessionIsRefusedNamingItsLine) {
  expect_error("at 1 key A\nat 2147483647 key B\n", "bad.txt:2: tick 2147483647 is 9942.1 hours in, past the longest session of 24 hours");
  const SessionLength hour{1.0};
  EXPECT_NO_THROW(parse_script("at 215999 key A\n", "s", 60, hour));
  try {
    parse_script("at 216000 key A\n", "s", 60, hour);
    FAIL() << "a tick an hour in was taken under a one-hour limit";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("s:1: tick 216000 is 1.0 hours in, past the longest session of 1 hours"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(parse_script("at 9000000 key A\n", "s", 60, SessionLength{48.0}).tick_count, 9000001u);
}

TEST(Script, AScriptWithNothingToPlayIsRefusedToPlay) {
  EXPECT_THROW(require_something_to_play(parse_script("# only\n\n   \n", "s"), "s"), ScriptError);
  EXPECT_NO_THROW(require_something_to_play(parse_script("at 600 end\n", "s"), "s")) << "an idle session of ten seconds";
  EXPECT_NO_THROW(require_something_to_play(parse_script("at 0 key A\n", "s"), "s"));
}

}  // namespace
}  // namespace sks::input
