#include "engine/input/script_writer.hpp"

#include <gtest/gtest.h>

#include "engine/input/keys.hpp"
#include "engine/input/script.hpp"

namespace sks::input {
namespace {

InputEvent event(std::uint32_t tick, EventKind kind, std::uint64_t time_us) {
  InputEvent e;
  e.tick = tick;
  e.kind = kind;
  e.time_us = time_us;
  return e;
}

// A bit of everything a live window journals, with times that are not the ticks' own.
InputTrack live_like_track() {
  InputTrack t;
  InputEvent hover = event(2, EventKind::pen_hover, 33'401);
  hover.pen_flags = pen_flag::in_range;
  hover.x = 640 * 256 + 37;
  hover.y = 360 * 256 + 255;
  hover.tilt_x = -1234;
  hover.tilt_y = 2500;
  t.events.push_back(hover);
  InputEvent down = hover;
  down.kind = EventKind::pen_down;
  down.tick = 3;
  down.time_us = 50'017;
  down.pen_flags = pen_flag::in_range | pen_flag::tip | pen_flag::eraser;
  down.pressure = 12'345;
  t.events.push_back(down);
  InputEvent move = down;
  move.time_us = 50'121;  // two samples of one tick, 0.1 ms apart
  move.x += 3 * 256;
  move.pressure = 65'535;
  move.pen_flags |= pen_flag::barrel | pen_flag::barrel2;
  t.events.push_back(move);
  InputEvent up = move;
  up.kind = EventKind::pen_up;
  up.tick = 5;
  up.time_us = 83'999;
  up.pressure = 0;
  up.pen_flags = pen_flag::in_range | pen_flag::eraser;
  t.events.push_back(up);
  t.events.push_back(event(6, EventKind::pen_leave, 90'000));
  InputEvent press = event(8, EventKind::mouse_down, 133'777);
  press.x = -12 * 256 - 1;  // off the canvas
  press.y = 700 * 256;
  press.button = static_cast<std::uint8_t>(MouseButton::right);
  press.mods = key_mod::ctrl | key_mod::shift;
  t.events.push_back(press);
  InputEvent drag = event(8, EventKind::mouse_move, 134'001);
  drag.x = 5;
  drag.y = 6;
  t.events.push_back(drag);
  InputEvent release = press;
  release.kind = EventKind::mouse_up;
  release.tick = 9;
  release.time_us = 150'000;
  t.events.push_back(release);
  InputEvent wheel = event(10, EventKind::scroll, 166'666);
  wheel.x = -128;
  wheel.y = 256 * 3;
  t.events.push_back(wheel);
  for (const std::int32_t key : {std::int32_t{'S'}, key::up, key::f1 + 4, std::int32_t{340}}) {
    InputEvent k = event(11, EventKind::key_down, 183'000 + static_cast<std::uint64_t>(key));
    k.key = key;
    k.mods = key_mod::alt;
    t.events.push_back(k);
    k.kind = EventKind::key_up;
    k.mods = 0;
    t.events.push_back(k);
  }
  InputEvent resize = event(12, EventKind::window_resize, 200'000);
  resize.x = 1920;
  resize.y = 1080;
  t.events.push_back(resize);
  t.events.push_back(event(12, EventKind::window_blur, 200'001));
  t.events.push_back(event(13, EventKind::window_focus, 216'000));
  t.events.push_back(event(14, EventKind::window_close, 233'333));
  t.tick_count = 20;
  return t;
}

TEST(ScriptWriter, EveryEventComesBackExactlyTimesIncluded) {
  const InputTrack track = live_like_track();
  const std::string text = write_script(track, "from a test\nsecond line");
  EXPECT_EQ(text.rfind("# from a test\n# second line\n", 0), 0u) << text;
  const InputTrack back = parse_script(text, "written.txt");
  ASSERT_EQ(back.events.size(), track.events.size()) << text;
  for (std::size_t i = 0; i < track.events.size(); ++i) EXPECT_EQ(back.events[i], track.events[i]) << "event " << i << "\n" << text;
  EXPECT_EQ(back.tick_count, track.tick_count) << "the session lasts as long";
}

TEST(ScriptWriter, LinesSayTheirTimeAndAKeyWithoutANameByItsCode) {
  const std::string text = write_script(live_like_track(), "");
  EXPECT_NE(text.find("at 3 pen down 640.14453125 360.99609375 pressure "), std::string::npos) << text;
  EXPECT_NE(text.find(" time 50.017\n"), std::string::npos);
  EXPECT_NE(text.find("at 8 mouse down -12.00390625 700 right ctrl shift time 133.777\n"), std::string::npos) << text;
  EXPECT_NE(text.find("at 11 key down key340 alt time 183.340\n"), std::string::npos) << text;
  EXPECT_NE(text.find("at 19 end\n"), std::string::npos);
}

TEST(ScriptWriter, AnEventNoLineCanGiveBackIsRefusedByTick) {
  InputTrack track;
  InputEvent leave = event(4, EventKind::pen_leave, 1000);
  leave.x = 99;  // a script's pen leave has no position
  track.events.push_back(leave);
  track.tick_count = 5;
  try {
    write_script(track, "");
    FAIL() << "written";
  } catch (const ScriptError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("tick 4: the pen leave event cannot be written", 0), 0u) << e.what();
  }
}

TEST(ScriptWriter, AnEmptyTrackIsAnEmptyScript) {
  EXPECT_EQ(write_script(InputTrack{}, ""), "");
}

}  // namespace
}  // namespace sks::input
