#include "engine/hid/vendor_layout.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/pen_decoder.hpp"
#include "engine/hid/recording.hpp"
#include "tests/support/hid_corpus.hpp"
#include "tests/support/hid_descriptors.hpp"

namespace sks::hid {
namespace {

using test::Bytes;

// A vendor mode as the table lays it out: report 8, X and Y split (high bytes after the
// pressure), tilt Y upside down, pad reports marked in byte 1, 0xc0 when the pen leaves.
const DeviceTable table = DeviceTable::parse(
    "[1234:0001]\nname: n\nsource: s\nwhy: w\nmode layout: split\nx max: 100000\ny max: 50000\npressure max: 8191\n"
    "[layout split]\nsource: s\nreport id: 08\nlength: 10\nout of range when: byte 1 = c0\nnot pen when: byte 1 & 10 = 10\n"
    "x: 2:16 8:8\ny: 4:16 9:8\npressure: 6:16\ntilt x: 10:8 signed\ntilt y: 11:8 signed negated\nbarrel: 1.1\neraser: 1.3\n",
    "t.txt");
const DeviceIdentity device{0x1234, 0x0001, {}};
// Report 8 as a vendor blob of 11 bytes, as Huion's vendor interface declares it.
const Bytes vendor_blob = {0x06, 0x00, 0xff, 0x09, 0x01, 0xa1, 0x01, 0x85, 0x08, 0x75, 0x58, 0x95, 0x01, 0x09, 0x01, 0x81, 0x02, 0xc0};

ReportStatus decode(PenDecoder& d, const Bytes& report, PenSample& s) { return d.decode(report, 0, s); }

TEST(VendorLayout, ReadsACaptureWhoseDescriptorHidesThePenInAVendorBlob) {
  PenDecoder d(parse_descriptor(vendor_blob), device, table);
  ASSERT_TRUE(d.has_pen());
  ASSERT_NE(d.vendor_layout(), nullptr);
  EXPECT_EQ(d.vendor_layout()->name, "split");
  PenSample s;
  // X 0x01_86a0 = 100000, Y 0x00_61a8 = 25000, pressure 4096, tilt 20 and -(-30), barrel.
  ASSERT_EQ(decode(d, {0x08, 0x02, 0xa0, 0x86, 0xa8, 0x61, 0x00, 0x10, 0x01, 0x00, 0x14, 0xe2}, s), ReportStatus::pen);
  EXPECT_EQ(s.x_raw, 100000);
  EXPECT_EQ(s.x, 1.0);
  EXPECT_EQ(s.y, 0.5);
  EXPECT_NEAR(s.pressure, 4096.0 / 8191.0, 1e-12);
  EXPECT_TRUE(s.tip) << "no tip bit: pressure is the tip";
  EXPECT_TRUE(s.barrel);
  EXPECT_EQ(s.tilt_x, 20.0);
  EXPECT_EQ(s.tilt_y, 30.0);
  EXPECT_TRUE(s.in_range);
  EXPECT_EQ(d.range_faults().total(), 0u);
}

TEST(VendorLayout, ByteTestsTellPadReportsAndLeavingFromThePen) {
  PenDecoder d(parse_descriptor(vendor_blob), device, table);
  PenSample s;
  EXPECT_EQ(decode(d, {0x08, 0x10, 0, 0, 0, 0, 0, 0, 0, 0}, s), ReportStatus::not_pen) << "a pad button";
  ASSERT_EQ(decode(d, {0x08, 0xc0, 0, 0, 0, 0, 0, 0, 0, 0}, s), ReportStatus::pen);
  EXPECT_FALSE(s.in_range);
  EXPECT_FALSE(s.tip);
  EXPECT_EQ(decode(d, {0x08, 0x00, 0, 0, 0, 0, 0, 0, 0}, s), ReportStatus::too_short);
  // Tilt past a short report reads as 0; the split's high byte as well.
  ASSERT_EQ(decode(d, {0x08, 0x00, 0x10, 0x00, 0x10, 0x00, 0x00, 0x00, 0x00, 0x00}, s), ReportStatus::pen);
  EXPECT_EQ(s.x_raw, 16);
  EXPECT_EQ(s.tilt_x, 0.0);
}

TEST(VendorLayout, TheDescriptorsOwnPenWinsUntilTheDeviceIsSwitched) {
  // digitizer_pen describes report 2 as a pen: a layout of report 2 waits for the switch.
  const DeviceTable own = DeviceTable::parse(
      "[1234:0001]\nname: n\nsource: s\nwhy: w\nmode switch: output 02 b0 04\nmode layout: r2\nx max: 100\ny max: 100\npressure max: 100\n"
      "[layout r2]\nsource: s\nreport id: 02\nlength: 8\nx: 2:16\ny: 4:16\npressure: 6:16\n",
      "t.txt");
  PenDecoder before(parse_descriptor(test::digitizer_pen), device, own);
  EXPECT_EQ(before.vendor_layout(), nullptr);
  DeviceIdentity switched = device;
  switched.switched = true;
  PenDecoder after(parse_descriptor(test::digitizer_pen), switched, own);
  ASSERT_NE(after.vendor_layout(), nullptr);
  PenSample s;
  ASSERT_EQ(after.decode(Bytes{0x02, 0x00, 50, 0, 25, 0, 100, 0}, 0, s), ReportStatus::pen);
  EXPECT_EQ(s.x, 0.5);
  EXPECT_EQ(s.y, 0.25);
  EXPECT_EQ(s.pressure, 1.0);
}

TEST(VendorLayout, ARowsModeMaximaLeaveTheDefaultModeAlone) {
  // The mode's maxima are not the descriptor's: in the default mode they would stretch the pen.
  const DeviceTable own = DeviceTable::parse(
      "[1234:0001]\nname: n\nsource: s\nwhy: w\nmode switch: output 02 b0 04\nmode layout: r9\nx max: 10\ny max: 10\npressure max: 10\n"
      "[layout r9]\nsource: s\nreport id: 09\nlength: 8\nx: 2:16\ny: 4:16\npressure: 6:16\n",
      "t.txt");
  PenDecoder d(parse_descriptor(test::digitizer_pen), device, own);
  PenSample s;
  ASSERT_EQ(d.decode(Bytes{0x02, 0x11, 0x00, 0x40, 0x00, 0x20, 0x00, 0x08, 0x94, 0x11, 0x48, 0xf4}, 0, s), ReportStatus::pen);
  EXPECT_NEAR(s.x, 0.5, 1e-3);
  EXPECT_EQ(d.range_faults().total(), 0u);
}

// The DIGImend Huion HS610 dump of its vendor interface (descriptor: an 11-byte vendor blob in
// report 8; reports: its full-resolution mode) decodes by the HS610's row, its firmware named as
// OpenTabletDriver's Huion/HS610.json names it, as the capture with hid-uclogic's descriptor does.
TEST(VendorLayout, TheHs610VendorCaptureDecodesByItsRow) {
  const auto vendor_path = test::hid_corpus_dir() / "digimend_Huion_HS610_if0.hid";
  const auto kernel_path = test::hid_corpus_dir() / "uclogic_v2_Huion_HS610_if0.hid";
  if (!std::filesystem::exists(vendor_path)) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  const Recording vendor = load_recording(vendor_path.string());
  const Recording kernel = load_recording(kernel_path.string());
  PenDecoder without(parse_descriptor(vendor.descriptor), {vendor.vendor, vendor.product, {}});
  EXPECT_FALSE(without.has_pen()) << "without the firmware string no row says what the blob is";
  PenDecoder by_row(parse_descriptor(vendor.descriptor), {vendor.vendor, vendor.product, "HUION_T194_190307"});
  PenDecoder by_kernel(parse_descriptor(kernel.descriptor), {kernel.vendor, kernel.product, {}});
  ASSERT_TRUE(by_row.uclogic_v2());
  std::size_t pens = 0, k = 0;
  for (const RecordedReport& r : vendor.reports) {
    PenSample s;
    if (by_row.decode(r.bytes, r.time_us, s) != ReportStatus::pen) continue;
    ++pens;
    // The kernel capture holds the same pen reports, the frame's removed.
    PenSample t;
    while (k < kernel.reports.size() && by_kernel.decode(kernel.reports[k].bytes, kernel.reports[k].time_us, t) != ReportStatus::pen) ++k;
    ASSERT_LT(k, kernel.reports.size());
    ++k;
    ASSERT_EQ(s.x_raw, t.x_raw);
    ASSERT_EQ(s.y_raw, t.y_raw);
    ASSERT_EQ(s.pressure_raw, t.pressure_raw);
    ASSERT_NEAR(s.x, t.x, 1e-9);
    ASSERT_EQ(s.tilt_y, t.tilt_y);
  }
  EXPECT_EQ(pens, 9155u);
  EXPECT_EQ(by_row.range_faults().total(), 0u);
}

}  // namespace
}  // namespace sks::hid
