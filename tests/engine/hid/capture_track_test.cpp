#include "engine/hid/capture_track.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "engine/hid/hid_error.hpp"
#include "engine/input/quantize.hpp"
#include "tests/support/hid_corpus.hpp"
#include "tests/support/hid_descriptors.hpp"

namespace sks::hid {
namespace {

using input::EventKind;

// The pen as an absolute mouse (report 9: buttons, X, Y, pressure 0..1023; no In Range).
RecordedReport mouse_report(std::uint64_t t, std::uint16_t x, std::uint16_t y, std::uint16_t pressure) {
  return {t, {0x09, static_cast<std::uint8_t>(pressure > 0 ? 1 : 0), static_cast<std::uint8_t>(x & 0xff),
              static_cast<std::uint8_t>(x >> 8), static_cast<std::uint8_t>(y & 0xff), static_cast<std::uint8_t>(y >> 8),
              static_cast<std::uint8_t>(pressure & 0xff), static_cast<std::uint8_t>(pressure >> 8)}, 0};
}

Recording mouse_capture() {
  Recording r;
  r.descriptor = test::mouse_pen;
  r.reports = {mouse_report(1000000, 16384, 16384, 0), mouse_report(1005000, 16384, 16384, 512),
               mouse_report(1010000, 20000, 16384, 600), mouse_report(1015000, 20000, 16384, 0),
               {1016000, {0x03, 0x00, 0x04}, 0},  // the keyboard: not a pen report
               mouse_report(2000000, 100, 100, 0)};
  return r;
}

TEST(HidCaptureTrack, ReportsBecomePenEventsAtTheTickTheirTimeFallsIn) {
  CaptureTrackSummary summary;
  const input::InputTrack track = capture_track(mouse_capture(), {}, 60, "t.hid", &summary);
  EXPECT_EQ(summary.reports, 6u);
  EXPECT_EQ(summary.pen_reports, 5u);
  std::vector<EventKind> kinds;
  for (const input::InputEvent& e : track.events) kinds.push_back(e.kind);
  EXPECT_EQ(kinds, (std::vector{EventKind::pen_hover, EventKind::pen_down, EventKind::pen_move, EventKind::pen_up,
                                EventKind::pen_leave, EventKind::pen_hover, EventKind::pen_leave}));
  ASSERT_EQ(track.events.size(), 7u);
  // 1.005 s is in tick 60; the silence after 1.015 s ends the stay 100 ms later, in tick 66.
  EXPECT_EQ(track.events[1].tick, 60u);
  EXPECT_EQ(track.events[1].time_us, 1005000u);
  EXPECT_EQ(track.events[4].tick, 66u);
  EXPECT_EQ(track.events[4].time_us, 1115000u);
  EXPECT_EQ(track.events[5].tick, 120u);
  EXPECT_EQ(track.events[6].tick, 126u) << "the capture's end closes the last stay too";
  EXPECT_EQ(track.tick_count, 127u);
  // A square tablet on the 16:9 canvas: its whole width, a band across its middle.
  EXPECT_EQ(track.events[1].x, input::quantize_position(16384.0 / 32767.0 * 1280.0));
  EXPECT_EQ(track.events[1].y, input::quantize_position(360.0 + (16384.0 / 32767.0 - 0.5) * 1280.0));
  EXPECT_EQ(track.events[1].pressure, input::quantize_pressure((512.0 / 1023.0 - 0.01) / 0.99));
}

TEST(HidCaptureTrack, TimeGoingBackStaysAtTheTickBefore) {
  Recording r = mouse_capture();
  r.reports[2].time_us = 900000;
  const input::InputTrack track = capture_track(r, {}, 60, "t.hid");
  for (std::size_t i = 1; i < track.events.size(); ++i) EXPECT_GE(track.events[i].tick, track.events[i - 1].tick);
}

TEST(HidCaptureTrack, AReportPastTheLongestSessionIsRefusedNamingItsLine) {
  Recording r = mouse_capture();
  r.reports.push_back(mouse_report(100000ull * 1000000ull, 100, 100, 0));  // 27.8 hours in
  r.reports.back().line = 12;
  try {
    capture_track(r, {}, 60, "t.hid");
    FAIL() << "a report 27.8 hours in was taken";
  } catch (const HidError& e) {
    EXPECT_NE(std::string(e.what()).find("t.hid:12: tick 6000000 is 27.8 hours in, past the longest session of 24 hours"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(capture_track(r, {}, 60, "t.hid", nullptr, {30.0}).events.back().tick, 6000006u);
}

TEST(HidCaptureTrack, ADeviceWithoutAPenIsRefused) {
  Recording r;
  r.descriptor = {0x05, 0x01, 0x09, 0x06, 0xa1, 0x01, 0x05, 0x07, 0x19, 0x00, 0x29, 0x65,
                  0x25, 0x65, 0x75, 0x08, 0x95, 0x02, 0x81, 0x00, 0xc0};
  try {
    capture_track(r, {}, 60, "kbd.hid");
    FAIL() << "no pen, no track";
  } catch (const HidError& e) {
    EXPECT_STREQ(e.what(), "kbd.hid: no pen in the report descriptor");
  }
  r.descriptor = {0xc0};
  EXPECT_THROW(capture_track(r, {}, 60, "bad.hid"), HidError);
}

std::string track_error(const std::string& capture) {
  try {
    capture_track(parse_recording(capture, "t.hid"), {}, 60, "t.hid");
  } catch (const HidError& e) {
    return e.what();
  }
  return "a track";
}

TEST(HidCaptureTrack, AFaultOfTheDescriptorNamesItsLineAndByte) {
  EXPECT_EQ(track_error("N: x\n# made up\nR: 3 05 01 c0\n"), "t.hid:3: report descriptor byte 2: End Collection without a Collection");
  EXPECT_EQ(track_error("N: x\nR: 4 05 01 27 ff\n"), "t.hid:2: report descriptor byte 2: item 0x27 is cut off by the end of the descriptor");
  EXPECT_EQ(track_error("R: 2 05 01\n"), "t.hid:1: no pen in the report descriptor");
}

TEST(HidCaptureTrack, EveryCorpusCaptureGivesAnOrderedTrackOnTheCanvas) {
  const auto files = test::hid_corpus_files();
  if (files.empty()) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  std::size_t captures = 0, strokes = 0;
  for (const auto& file : files) {
    const Recording r = load_recording(file.string());
    if (r.reports.empty()) continue;
    input::InputTrack track;
    try {
      track = capture_track(r, {}, 60, file.string());
    } catch (const HidError&) {
      continue;  // pad and keyboard interfaces, and the two vendor-blob recordings
    }
    ++captures;
    int depth = 0;
    for (std::size_t i = 0; i < track.events.size(); ++i) {
      const input::InputEvent& e = track.events[i];
      if (i > 0) {
        ASSERT_GE(e.tick, track.events[i - 1].tick) << file;
      }
      ASSERT_LT(e.tick, track.tick_count) << file;
      ASSERT_GE(e.x, 0) << file;
      ASSERT_LE(e.x, 1280 * 256) << file;
      ASSERT_GE(e.y, 0) << file;
      ASSERT_LE(e.y, 720 * 256) << file;
      if (e.kind == EventKind::pen_down) {
        ASSERT_EQ(depth, 0) << file << " event " << i;
        ++depth;
        ++strokes;
      }
      if (e.kind == EventKind::pen_up) {
        ASSERT_EQ(depth, 1) << file << " event " << i;
        --depth;
      }
      if (e.kind == EventKind::pen_move) {
        ASSERT_EQ(depth, 1) << file << " event " << i;
      }
      if (e.kind == EventKind::pen_hover || e.kind == EventKind::pen_leave) {
        ASSERT_EQ(depth, 0) << file << " event " << i;
        ASSERT_EQ(e.pressure, 0) << file;
      }
    }
    EXPECT_EQ(depth, 0) << file << ": the last stroke is closed";
  }
  EXPECT_EQ(captures, 26u);
  EXPECT_GT(strokes, 100u) << strokes;
}

}  // namespace
}  // namespace sks::hid
