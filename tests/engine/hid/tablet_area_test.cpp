#include "engine/hid/tablet_area.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/pen_layout.hpp"
#include "tests/support/hid_descriptors.hpp"

namespace sks::hid {
namespace {

constexpr double wide = 16.0 / 9.0;

TEST(HidTabletArea, AWholeTabletOfTheCanvasAspectCoversTheCanvas) {
  const TabletArea whole;
  const CanvasPoint tl = tablet_to_canvas(0.0, 0.0, whole, wide);
  const CanvasPoint br = tablet_to_canvas(1.0, 1.0, whole, wide);
  const CanvasPoint mid = tablet_to_canvas(0.5, 0.25, whole, wide);
  EXPECT_NEAR(tl.x, 0.0, 1e-9);
  EXPECT_NEAR(tl.y, 0.0, 1e-9);
  EXPECT_NEAR(br.x, 1280.0, 1e-9);
  EXPECT_NEAR(br.y, 720.0, 1e-9);
  EXPECT_NEAR(mid.x, 640.0, 1e-9);
  EXPECT_NEAR(mid.y, 180.0, 1e-9);
}

TEST(HidTabletArea, ATallerTabletLosesItsTopAndBottomBandsAndKeepsCirclesRound) {
  // 16:10: the used band is 16:9, centred; a step of 0.1 of the width and the same physical
  // length in y move the same number of pixels.
  const double aspect = 1.6;
  const TabletArea whole;
  const CanvasPoint a = tablet_to_canvas(0.5, 0.5, whole, aspect);
  EXPECT_NEAR(a.x, 640.0, 1e-9);
  EXPECT_NEAR(a.y, 360.0, 1e-9);
  const CanvasPoint right = tablet_to_canvas(0.6, 0.5, whole, aspect);
  const CanvasPoint down = tablet_to_canvas(0.5, 0.5 + 0.1 * aspect, whole, aspect);
  EXPECT_NEAR(right.x - a.x, 128.0, 1e-9);
  EXPECT_NEAR(down.y - a.y, 128.0, 1e-9);
  // The top band lies above the canvas and is clamped to its edge.
  EXPECT_EQ(tablet_to_canvas(0.5, 0.01, whole, aspect).y, 0.0);
  EXPECT_EQ(tablet_to_canvas(0.5, 0.99, whole, aspect).y, 720.0);
}

TEST(HidTabletArea, AWiderTabletLosesItsSideBands) {
  const double aspect = 2.0;
  const TabletArea whole;
  EXPECT_NEAR(tablet_to_canvas(0.5, 0.0, whole, aspect).y, 0.0, 1e-9);
  EXPECT_NEAR(tablet_to_canvas(0.5, 1.0, whole, aspect).y, 720.0, 1e-9);
  // Used width: 16/9 of 2, from 1/18 to 17/18 of the tablet.
  EXPECT_NEAR(tablet_to_canvas(1.0 / 18.0, 0.5, whole, aspect).x, 0.0, 1e-9);
  EXPECT_NEAR(tablet_to_canvas(17.0 / 18.0, 0.5, whole, aspect).x, 1280.0, 1e-9);
  EXPECT_EQ(tablet_to_canvas(0.01, 0.5, whole, aspect).x, 0.0);
}

TEST(HidTabletArea, ASubAreaMapsOntoTheWholeCanvas) {
  const TabletArea left_half{0.0, 0.25, 0.5, 0.75};  // on a 16:9 tablet that is 16:9 too
  EXPECT_NEAR(tablet_to_canvas(0.0, 0.25, left_half, wide).x, 0.0, 1e-9);
  EXPECT_NEAR(tablet_to_canvas(0.5, 0.75, left_half, wide).x, 1280.0, 1e-9);
  EXPECT_NEAR(tablet_to_canvas(0.5, 0.75, left_half, wide).y, 720.0, 1e-9);
  EXPECT_NEAR(tablet_to_canvas(0.25, 0.5, left_half, wide).x, 640.0, 1e-9);
  EXPECT_EQ(tablet_to_canvas(0.9, 0.9, left_half, wide).x, 1280.0) << "outside the area: clamped";
}

TEST(HidTabletArea, BadAreasAreRefused) {
  EXPECT_NO_THROW(check_tablet_area({}));
  EXPECT_THROW(check_tablet_area({0.5, 0.0, 0.5, 1.0}), std::runtime_error);
  EXPECT_THROW(check_tablet_area({0.0, 0.6, 1.0, 0.4}), std::runtime_error);
  EXPECT_THROW(check_tablet_area({-0.1, 0.0, 1.0, 1.0}), std::runtime_error);
  EXPECT_THROW(check_tablet_area({0.0, 0.0, 1.5, 1.0}), std::runtime_error);
}

TEST(HidTabletArea, AspectFromThePhysicalSizeElseTheLogicalRange) {
  PenReport pen;
  pen.x.logical_max = 32767;
  pen.y.logical_max = 32767;
  EXPECT_DOUBLE_EQ(tablet_aspect(pen), 1.0) << "Huion's default mode: the same range on both axes";
  pen.x.length_mm = 254.0;
  pen.y.length_mm = 158.75;
  EXPECT_DOUBLE_EQ(tablet_aspect(pen), 1.6);
  pen.x.length_mm = 0.0;
  pen.x.logical_max = 50800;
  pen.y.logical_max = 31750;
  EXPECT_DOUBLE_EQ(tablet_aspect(pen), 1.6);
  EXPECT_DOUBLE_EQ(tablet_aspect(PenReport{}), 1.0);
}

TEST(HidTabletArea, ThePenLayoutGivesLengthsInMillimetres) {
  // X 0..50800 over 0..10000 thousandths of an inch (UC-Logic v2's own descriptor).
  const test::Bytes d = {0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01, 0x85, 0x02, 0x09, 0x20, 0xa1, 0x00, 0x09, 0x42, 0x15, 0x00,
                   0x25, 0x01, 0x75, 0x01, 0x95, 0x01, 0x81, 0x02, 0x95, 0x07, 0x81, 0x03, 0x05, 0x01, 0x65, 0x13,
                   0x55, 0x0d, 0x09, 0x30, 0x27, 0x70, 0xc6, 0x00, 0x00, 0x47, 0x10, 0x27, 0x00, 0x00, 0x75, 0x18,
                   0x95, 0x01, 0x81, 0x02, 0x09, 0x31, 0x27, 0x06, 0x7c, 0x00, 0x00, 0x47, 0x6a, 0x18, 0x00, 0x00,
                   0x81, 0x02, 0xc0, 0xc0};
  const PenLayout pens = find_pens(parse_descriptor(d));
  ASSERT_EQ(pens.reports.size(), 1u);
  EXPECT_NEAR(pens.reports[0].x.length_mm, 254.0, 1e-9);
  EXPECT_NEAR(pens.reports[0].y.length_mm, 158.75, 1e-9);
  EXPECT_NEAR(tablet_aspect(pens.reports[0]), 1.6, 1e-12);
}

}  // namespace
}  // namespace sks::hid
