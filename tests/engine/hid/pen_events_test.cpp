#include "engine/hid/pen_events.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "engine/hid/descriptor.hpp"
#include "engine/input/quantize.hpp"
#include "tests/support/hid_descriptors.hpp"

namespace sks::hid {
namespace {

using input::EventKind;
using input::InputEvent;
namespace flag = input::pen_flag;

PenSample at(double x, double y, double pressure, std::uint64_t t) {
  PenSample s;
  s.x = x;
  s.y = y;
  s.pressure = pressure;
  s.in_range = true;
  s.tip = pressure > 0.0;
  s.time_us = t;
  return s;
}

std::vector<EventKind> kinds(const std::vector<InputEvent>& events) {
  std::vector<EventKind> k;
  for (const InputEvent& e : events) k.push_back(e.kind);
  return k;
}

const TabletShape wide_with_pressure{16.0 / 9.0, true};

TEST(HidPenEvents, AStrokeIsHoverDownMovesUpLeave) {
  PenEventMapper m({}, wide_with_pressure);
  std::vector<InputEvent> out;
  m.map(at(0.5, 0.5, 0.0, 10), out);
  m.map(at(0.5, 0.5, 0.03, 20), out);  // under the press threshold: still hovering
  m.map(at(0.5, 0.5, 0.2, 30), out);
  m.map(at(0.6, 0.5, 0.005, 40), out);
  PenSample gone = at(0.6, 0.5, 0.0, 50);
  gone.in_range = false;
  m.map(gone, out);
  EXPECT_EQ(kinds(out), (std::vector{EventKind::pen_hover, EventKind::pen_hover, EventKind::pen_down, EventKind::pen_up,
                                     EventKind::pen_leave}));
  EXPECT_EQ(out[2].x, input::quantize_position(640.0));
  EXPECT_EQ(out[2].y, input::quantize_position(360.0));
  EXPECT_EQ(out[2].pressure, input::quantize_pressure(0.19 / 0.99));
  EXPECT_EQ(out[2].pen_flags, flag::tip | flag::in_range);
  EXPECT_EQ(out[2].time_us, 30u);
  EXPECT_EQ(out[0].pressure, 0) << "hover has no pressure";
  EXPECT_EQ(out[0].pen_flags, flag::in_range);
  EXPECT_EQ(out[3].pressure, 0) << "a lift has pressure 0";
  EXPECT_EQ(out[3].x, input::quantize_position(768.0));
  EXPECT_EQ(out[4].pen_flags, 0);
  EXPECT_EQ(out[4].x, out[3].x) << "leave where the pen was";
  EXPECT_EQ(out[4].tick, 0u) << "the tick is the caller's to stamp";
  EXPECT_FALSE(m.in_range());
}

TEST(HidPenEvents, TiltAndBarrelAreCarried) {
  PenEventMapper m({}, wide_with_pressure);
  std::vector<InputEvent> out;
  PenSample s = at(0.1, 0.1, 0.5, 1);
  s.has_tilt = true;
  s.tilt_x = 42.0;
  s.tilt_y = -18.5;
  s.barrel = true;
  m.map(s, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, EventKind::pen_down);
  EXPECT_EQ(out[0].tilt_x, 4200);
  EXPECT_EQ(out[0].tilt_y, -1850);
  EXPECT_EQ(out[0].pen_flags, flag::tip | flag::in_range | flag::barrel);
  s.barrel = false;
  s.barrel2 = true;
  s.time_us = 2;
  m.map(s, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].pen_flags, flag::tip | flag::in_range | flag::barrel2) << "the second button is its own";
}

TEST(HidPenEvents, TheEraserEndIsItsOwnTool) {
  PenEventMapper m({}, wide_with_pressure);
  std::vector<InputEvent> out;
  m.map(at(0.5, 0.5, 0.5, 1), out);  // drawing with the tip
  PenSample flipped = at(0.5, 0.5, 0.5, 2);
  flipped.eraser = true;
  m.map(flipped, out);
  m.map(flipped, out);
  EXPECT_EQ(kinds(out), (std::vector{EventKind::pen_down, EventKind::pen_up, EventKind::pen_leave, EventKind::pen_down,
                                     EventKind::pen_move}));
  EXPECT_EQ(out[1].pen_flags & flag::eraser, 0) << "the pen's stroke ends as the pen's";
  EXPECT_EQ(out[3].pen_flags, flag::tip | flag::in_range | flag::eraser);
  EXPECT_EQ(out[4].pen_flags & flag::eraser, flag::eraser);
}

TEST(HidPenEvents, WithoutPressureTheDeviceTipDecidesAtFullPressure) {
  PenEventMapper m({}, {1.0, false});
  std::vector<InputEvent> out;
  PenSample s = at(0.5, 0.5, 0.0, 1);
  m.map(s, out);
  s.tip = true;
  m.map(s, out);
  s.tip = false;
  m.map(s, out);
  EXPECT_EQ(kinds(out), (std::vector{EventKind::pen_hover, EventKind::pen_down, EventKind::pen_up}));
  EXPECT_EQ(out[1].pressure, 65535);
}

TEST(HidPenEvents, TheAreaAndCurveApply) {
  PenMappingSettings settings;
  settings.area = {0.5, 0.5, 1.0, 1.0};
  settings.pressure.softness = 0.5;
  PenEventMapper m(settings, wide_with_pressure);
  std::vector<InputEvent> out;
  m.map(at(0.75, 0.75, 0.5, 1), out);
  EXPECT_EQ(out[0].x, input::quantize_position(640.0));
  EXPECT_EQ(out[0].y, input::quantize_position(360.0));
  EXPECT_EQ(out[0].pressure, input::quantize_pressure(pressure_curve(0.49 / 0.99, 0.5)));
  settings.area = {0.5, 0.0, 0.5, 1.0};
  EXPECT_THROW(PenEventMapper(settings, wide_with_pressure), std::runtime_error);
}

TEST(HidPenEvents, TheShapeComesFromTheLayout) {
  const TabletShape digitizer = tablet_shape(find_pens(parse_descriptor(test::digitizer_pen)));
  EXPECT_TRUE(digitizer.has_pressure);
  EXPECT_DOUBLE_EQ(digitizer.aspect, 1.0);
  EXPECT_FALSE(tablet_shape(PenLayout{}).has_pressure);
}

}  // namespace
}  // namespace sks::hid
