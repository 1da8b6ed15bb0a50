#include "engine/hid/pen_layout.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/recording.hpp"
#include "tests/support/hid_corpus.hpp"
#include "tests/support/hid_descriptors.hpp"

namespace sks::hid {
namespace {

using test::Bytes;
using test::digitizer_pen;
using test::mouse_pen;

TEST(HidPenLayout, FindsADigitizerPen) {
  const PenLayout pens = find_pens(parse_descriptor(digitizer_pen));
  ASSERT_EQ(pens.reports.size(), 1u);
  const PenReport& r = pens.reports[0];
  EXPECT_EQ(r.report_id, 2);
  EXPECT_FALSE(r.as_mouse);
  EXPECT_EQ(r.byte_length, 12u);
  EXPECT_EQ(r.tip.bit_offset, 8u) << "after the ID byte";
  EXPECT_EQ(r.barrel.bit_offset, 9u);
  EXPECT_EQ(r.invert.bit_offset, 10u);
  EXPECT_EQ(r.eraser.bit_offset, 11u);
  EXPECT_EQ(r.in_range.bit_offset, 12u);
  EXPECT_EQ(r.x.bit_offset, 16u);
  EXPECT_EQ(r.y.bit_offset, 32u);
  EXPECT_EQ(r.pressure.logical_max, 4095);
  EXPECT_EQ(r.tilt_x.bit_offset, 64u);
  EXPECT_TRUE(r.tilt_x.is_signed);
  EXPECT_DOUBLE_EQ(r.tilt_x.degrees_offset + r.tilt_x.degrees_per_unit * 9000, 90.0);
  EXPECT_DOUBLE_EQ(r.tilt_y.degrees_offset + r.tilt_y.degrees_per_unit * -4500, -45.0);
  EXPECT_TRUE(pens.input_ids.test(2));
}

TEST(HidPenLayout, FindsThePenDisguisedAsAMouse) {
  const PenLayout pens = find_pens(parse_descriptor(mouse_pen));
  ASSERT_EQ(pens.reports.size(), 1u);
  const PenReport& r = pens.reports[0];
  EXPECT_TRUE(r.as_mouse);
  EXPECT_EQ(r.tip.bit_offset, 8u) << "button 1 is the tip";
  EXPECT_EQ(r.barrel.bit_offset, 9u);
  EXPECT_EQ(r.barrel2.bit_offset, 10u);
  EXPECT_EQ(r.pressure.bit_offset, 48u);
  EXPECT_FALSE(r.in_range.present());
}

TEST(HidPenLayout, AnOrdinaryMouseIsNoPen) {
  const Bytes mouse = {0x05, 0x01, 0x09, 0x02, 0xa1, 0x01, 0x09, 0x01, 0xa1, 0x00, 0x05, 0x09, 0x19, 0x01, 0x29, 0x03,
                       0x25, 0x01, 0x75, 0x01, 0x95, 0x03, 0x81, 0x02, 0x95, 0x05, 0x81, 0x01, 0x05, 0x01, 0x09, 0x30,
                       0x09, 0x31, 0x15, 0x81, 0x25, 0x7f, 0x75, 0x08, 0x95, 0x02, 0x81, 0x06, 0xc0, 0xc0};
  EXPECT_TRUE(find_pens(parse_descriptor(mouse)).reports.empty());
}

TEST(HidPenLayout, MapsWacomsVendorPage) {
  // Wacom's generic pen on page 0xFF0D: the application 0xFF0D0002 (pen), 0xFF0D0042 tip switch,
  // 0xFF0D0130/0131 X/Y (Generic Desktop 0x30/0x31), 0xFF0D0030 pressure.
  const Bytes wacom = {0x06, 0x0d, 0xff, 0x09, 0x02, 0xa1, 0x01, 0x85, 0x10, 0x09, 0x20, 0xa1, 0x00, 0x09, 0x42,
                       0x09, 0x32, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x02, 0x81, 0x02, 0x95, 0x06, 0x81,
                       0x03, 0x0a, 0x30, 0x01, 0x0a, 0x31, 0x01, 0x27, 0xff, 0xff, 0x00, 0x00, 0x75, 0x18, 0x95,
                       0x02, 0x81, 0x02, 0x09, 0x30, 0x26, 0xff, 0x1f, 0x75, 0x10, 0x95, 0x01, 0x81, 0x02, 0xc0,
                       0xc0};
  const PenLayout pens = find_pens(parse_descriptor(wacom));
  ASSERT_EQ(pens.reports.size(), 1u);
  EXPECT_EQ(pens.reports[0].x.bit_size, 24u);
  EXPECT_EQ(pens.reports[0].y.bit_offset, 40u);
  EXPECT_EQ(pens.reports[0].pressure.logical_max, 8191);
  EXPECT_TRUE(pens.reports[0].in_range.present());
}

TEST(HidPenLayout, TiltWithoutAnAngleUnitSpansSixtyFourDegrees) {
  Field f;
  f.logical_min = -127;
  f.logical_max = 127;
  PenValue v;
  set_tilt_scale(f, v);
  EXPECT_DOUBLE_EQ(v.degrees_offset + v.degrees_per_unit * 127, 64.0);
  EXPECT_DOUBLE_EQ(v.degrees_offset + v.degrees_per_unit * -127, -64.0);
  f.unit = 0x12;  // radians, -1.57..1.57 with exponent -2
  f.physical_min = -157;
  f.physical_max = 157;
  f.unit_exponent = -2;
  set_tilt_scale(f, v);
  EXPECT_NEAR(v.degrees_offset + v.degrees_per_unit * 127, 89.95, 0.01);
  f.unit_exponent = 400;  // 10^400 degrees per unit is no unit at all
  set_tilt_scale(f, v);
  EXPECT_DOUBLE_EQ(v.degrees_offset + v.degrees_per_unit * 127, 64.0);
}

// The corpus: which devices have a pen, of which kind. Every device file there is a pen tablet or
// one interface of one; the few without a pen are pads, keyboards and touch interfaces.
TEST(HidPenLayout, CorpusFigures) {
  const auto files = test::hid_corpus_files();
  if (files.empty()) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  std::size_t with_pen = 0, as_mouse = 0, with_tilt = 0;
  for (const auto& file : files) {
    const PenLayout pens = find_pens(parse_descriptor(load_recording(file.string()).descriptor));
    if (pens.reports.empty()) continue;
    ++with_pen;
    bool mouse = false, tilt = false;
    for (const PenReport& r : pens.reports) {
      mouse = mouse || r.as_mouse;
      tilt = tilt || r.tilt_x.present();
    }
    as_mouse += mouse;
    with_tilt += tilt;
  }
  std::printf("hid corpus: %zu descriptors, %zu with a pen (%zu as an absolute mouse, %zu with tilt)\n", files.size(),
              with_pen, as_mouse, with_tilt);
  EXPECT_GE(with_pen, 300u);
}

}  // namespace
}  // namespace sks::hid
