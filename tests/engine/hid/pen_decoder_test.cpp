#include "engine/hid/pen_decoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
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

PenSample decode(PenDecoder& d, const Bytes& report, std::uint64_t t = 0) {
  PenSample s;
  EXPECT_EQ(d.decode(report, t, s), ReportStatus::pen);
  return s;
}

TEST(HidPenDecoder, DecodesADigitizerPen) {
  PenDecoder d(parse_descriptor(digitizer_pen));
  // Tip and in range; X 16384, Y 8192, pressure 2048, tilt 45.00 and -30.00 degrees.
  const PenSample s = decode(d, {0x02, 0x11, 0x00, 0x40, 0x00, 0x20, 0x00, 0x08, 0x94, 0x11, 0x48, 0xf4}, 5);
  EXPECT_EQ(s.report_id, 2);
  EXPECT_EQ(s.time_us, 5u);
  EXPECT_NEAR(s.x, 16384.0 / 32767.0, 1e-12);
  EXPECT_NEAR(s.y, 8192.0 / 32767.0, 1e-12);
  EXPECT_NEAR(s.pressure, 2048.0 / 4095.0, 1e-12);
  EXPECT_TRUE(s.has_tilt);
  EXPECT_NEAR(s.tilt_x, 45.0, 1e-9);
  EXPECT_NEAR(s.tilt_y, -30.0, 1e-9);
  EXPECT_TRUE(s.tip);
  EXPECT_TRUE(s.in_range);
  EXPECT_FALSE(s.eraser);
  EXPECT_EQ(s.x_raw, 16384);
}

TEST(HidPenDecoder, EraserInvertAndInRangeFollowTheKernel) {
  PenDecoder d(parse_descriptor(digitizer_pen));
  const Bytes hover_eraser = {0x02, 0x14, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};  // Invert + In Range
  const PenSample hover = decode(d, hover_eraser);
  EXPECT_TRUE(hover.eraser);
  EXPECT_FALSE(hover.tip);
  const PenSample erasing = decode(d, {0x02, 0x08, 0, 0, 0, 0, 0x00, 0x04, 0, 0, 0, 0});  // Eraser with pressure, In Range dropped
  EXPECT_TRUE(erasing.eraser);
  EXPECT_TRUE(erasing.tip) << "the eraser end touching";
  EXPECT_TRUE(erasing.in_range) << "touching implies in range (GXTP drops In Range on contact)";
  const PenSample out = decode(d, {0x02, 0x02, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_FALSE(out.in_range);
  EXPECT_TRUE(out.barrel);
}

TEST(HidPenDecoder, AHoveringPressThroughTheEraserBitIsNeverATip) {
  PenDecoder d(parse_descriptor(digitizer_pen));
  const PenSample hover = decode(d, {0x02, 0x18, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});  // Eraser + In Range, zero pressure
  EXPECT_FALSE(hover.tip);
  EXPECT_TRUE(hover.in_range);
  EXPECT_TRUE(hover.eraser) << "without a row, the eraser end hovering";
}

TEST(HidPenDecoder, ARowMakesInvertOrEraserTheSecondBarrelButton) {
  const DeviceTable table = DeviceTable::parse(
      "[1234:0001]\nname: invert pen\nsource: s\nwhy: w\ninvert bit: barrel2\n"
      "[1234:0002]\nname: eraser pen\nsource: s\nwhy: w\neraser bit: barrel2\n",
      "t.txt");
  PenDecoder invert_pen(parse_descriptor(digitizer_pen), {0x1234, 0x0001, {}}, table);
  const PenSample pressed = decode(invert_pen, {0x02, 0x14, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});  // Invert + In Range
  EXPECT_FALSE(pressed.eraser);
  EXPECT_TRUE(pressed.barrel2);
  EXPECT_FALSE(pressed.barrel) << "each button keeps its own identity";
  PenDecoder eraser_pen(parse_descriptor(digitizer_pen), {0x1234, 0x0002, {}}, table);
  const PenSample drawing = decode(eraser_pen, {0x02, 0x19, 0, 0, 0, 0, 0x00, 0x04, 0, 0, 0, 0});  // Tip + Eraser + In Range
  EXPECT_TRUE(drawing.tip);
  EXPECT_FALSE(drawing.eraser) << "drawing with the second button held, not erasing";
  EXPECT_TRUE(drawing.barrel2);
}

TEST(HidPenDecoder, ValuesPastTheDeclaredRangeAreClamped) {
  PenDecoder d(parse_descriptor(digitizer_pen));
  // Pressure 0xffff in a 0..4095 field, tilt 0x7fff past 90 degrees.
  const PenSample s = decode(d, {0x02, 0x11, 0xff, 0x7f, 0x00, 0x00, 0xff, 0xff, 0xff, 0x7f, 0x00, 0x80});
  EXPECT_EQ(s.x, 1.0);
  EXPECT_EQ(s.y, 0.0);
  EXPECT_EQ(s.pressure, 1.0);
  EXPECT_EQ(s.tilt_x, 90.0);
  EXPECT_EQ(s.tilt_y, -90.0);
}

TEST(HidPenDecoder, ThePenAsAMouseAndItsProximityTimeout) {
  PenDecoder d(parse_descriptor(mouse_pen));
  EXPECT_EQ(d.proximity_timeout_us(), default_proximity_timeout_us);
  const PenSample s = decode(d, {0x09, 0x03, 0xff, 0x3f, 0xff, 0x7f, 0xff, 0x01}, 1000);
  EXPECT_TRUE(s.tip) << "button 1";
  EXPECT_TRUE(s.barrel) << "button 2";
  EXPECT_TRUE(s.in_range) << "no In Range usage: in range while it reports";
  EXPECT_FALSE(s.has_tilt);
  EXPECT_NEAR(s.pressure, 511.0 / 1023.0, 1e-12);
  EXPECT_FALSE(d.expire(1000 + default_proximity_timeout_us - 1));
  const std::optional<PenSample> leave = d.expire(1000 + default_proximity_timeout_us + 5);
  ASSERT_TRUE(leave);
  EXPECT_TRUE(leave->synthetic);
  EXPECT_FALSE(leave->in_range);
  EXPECT_FALSE(leave->tip);
  EXPECT_EQ(leave->time_us, 1000 + default_proximity_timeout_us);
  EXPECT_EQ(leave->x, s.x);
  EXPECT_FALSE(d.expire(10000000)) << "one leave per stay in range";
}

TEST(HidPenDecoder, OtherShortAndUnknownReports) {
  PenDecoder d(parse_descriptor(mouse_pen));
  PenSample s;
  EXPECT_EQ(d.decode(Bytes{0x03, 0x04, 0x00}, 0, s), ReportStatus::not_pen);
  EXPECT_EQ(d.decode(Bytes{0x07, 0x00}, 0, s), ReportStatus::unknown_id);
  EXPECT_EQ(d.decode(Bytes{0x09, 0x01, 0x00}, 0, s), ReportStatus::too_short);
  EXPECT_EQ(d.decode(Bytes{}, 0, s), ReportStatus::too_short);
  EXPECT_EQ(d.decode(Bytes{0x09, 0x01, 0, 0, 0, 0, 0, 0, 0xaa, 0xbb}, 0, s), ReportStatus::pen) << "extra bytes are ignored";
}

TEST(HidPenDecoder, ADeviceTableRowGivesTheRealPressureRange) {
  // The XP-Pen G430 declares pressure 0..1023 and sends up to 2047 (../shared/notes/hid.md §4.5).
  PenDecoder plain(parse_descriptor(mouse_pen));
  PenDecoder g430(parse_descriptor(mouse_pen), {0x28bd, 0x0075, {}});
  ASSERT_NE(g430.row(), nullptr);
  const Bytes report = {0x09, 0x01, 0, 0, 0, 0, 0xff, 0x03};
  EXPECT_EQ(decode(plain, report).pressure, 1.0);
  EXPECT_NEAR(decode(g430, report).pressure, 1023.0 / 2047.0, 1e-12);
}

// The real recordings: every report of every file decodes to a pen sample or is another of the
// device's reports, and every value stays in its range.
TEST(HidPenDecoder, EveryCorpusReportDecodesInRange) {
  const auto files = test::hid_corpus_files();
  if (files.empty()) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  std::map<ReportStatus, std::size_t> counts;
  std::size_t reports = 0, tips = 0, with_tilt = 0, jumps = 0;
  for (const auto& file : files) {
    const Recording r = load_recording(file.string());
    PenDecoder d(parse_descriptor(r.descriptor), {r.vendor, r.product, {}});
    PenSample previous;
    bool previous_in_range = false;
    for (const RecordedReport& report : r.reports) {
      ++reports;
      PenSample s;
      const ReportStatus status = d.decode(report.bytes, report.time_us, s);
      ++counts[status];
      if (status != ReportStatus::pen) {
        EXPECT_EQ(status, ReportStatus::not_pen) << file.filename().string() << ":" << report.line;
        continue;
      }
      ASSERT_TRUE(s.x >= 0.0 && s.x <= 1.0 && s.y >= 0.0 && s.y <= 1.0) << file.filename().string() << ":" << report.line;
      ASSERT_TRUE(s.pressure >= 0.0 && s.pressure <= 1.0) << file.filename().string() << ":" << report.line;
      ASSERT_TRUE(std::abs(s.tilt_x) <= 90.0 && std::abs(s.tilt_y) <= 90.0) << file.filename().string() << ":" << report.line;
      ASSERT_TRUE(!s.tip || s.in_range) << file.filename().string() << ":" << report.line;
      tips += s.tip;
      with_tilt += s.has_tilt && (s.tilt_x != 0.0 || s.tilt_y != 0.0);
      // Positions while in range move little between reports 2-8 ms apart; a jump of a fifth of the
      // tablet happens only where two dumps were joined in one file.
      if (previous_in_range && s.in_range && s.report_id == previous.report_id &&
          (std::abs(s.x - previous.x) > 0.2 || std::abs(s.y - previous.y) > 0.2))
        ++jumps;
      previous = s;
      previous_in_range = s.in_range;
    }
  }
  std::printf("hid corpus: %zu reports: %zu pen (%zu touching, %zu with tilt), %zu other; %zu jumps over 0.2\n", reports,
              counts[ReportStatus::pen], tips, with_tilt, counts[ReportStatus::not_pen], jumps);
  EXPECT_EQ(reports, 213848u);
  EXPECT_GT(counts[ReportStatus::pen], 190000u);
}

// Hand-checked first reports of known tablets (raw bytes read off the E: lines by hand).
class KnownTablets : public ::testing::Test {
 protected:
  static PenSample first(const std::string& name) {
    const auto path = test::hid_corpus_dir() / name;
    const Recording r = load_recording(path.string());
    PenDecoder d(parse_descriptor(r.descriptor), {r.vendor, r.product, {}});
    PenSample s;
    EXPECT_EQ(d.decode(r.reports.at(0).bytes, r.reports[0].time_us, s), ReportStatus::pen);
    return s;
  }
  void SetUp() override {
    if (!std::filesystem::is_directory(test::hid_corpus_dir())) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  }
};

TEST_F(KnownTablets, Huion580AsAMouse) {
  // 09 00 8c 03 6d 03 00 00: report 9, X 0x038c and Y 0x036d of 2048, no pressure.
  const PenSample s = first("digimend_Huion_580_if0.hid");
  EXPECT_EQ(s.report_id, 9);
  EXPECT_NEAR(s.x, 908.0 / 2048.0, 1e-12);
  EXPECT_NEAR(s.y, 877.0 / 2048.0, 1e-12);
  EXPECT_EQ(s.pressure, 0.0);
  EXPECT_FALSE(s.tip);
  EXPECT_TRUE(s.in_range);
}

TEST_F(KnownTablets, XpPenG430) {
  // 09 00 70 46 a9 5c 00 00: X 0x4670 and Y 0x5ca9 of 32767.
  const PenSample s = first("digimend_XP-Pen_G430_if0.hid");
  EXPECT_NEAR(s.x, 18032.0 / 32767.0, 1e-12);
  EXPECT_NEAR(s.y, 23721.0 / 32767.0, 1e-12);
  EXPECT_FALSE(s.tip);
}

TEST_F(KnownTablets, HuionHs610InItsFullResolutionMode) {
  // 08 80 6f 53 34 38 00 00 00 00 d6 12: X 0x00536f of 50800, Y 0x003834 of 31750, tilt -42 and
  // -(18) degrees (Y tilt is reported upside down).
  const PenSample s = first("uclogic_v2_Huion_HS610_if0.hid");
  EXPECT_EQ(s.x_raw, 21359);
  EXPECT_NEAR(s.x, 21359.0 / 50800.0, 1e-12);
  EXPECT_NEAR(s.y, 14388.0 / 31750.0, 1e-12);
  EXPECT_EQ(s.tilt_x, -42.0);
  EXPECT_EQ(s.tilt_y, -18.0);
  EXPECT_TRUE(s.in_range);
}

}  // namespace
}  // namespace sks::hid

namespace sks::hid {
namespace {

// Whether a corpus capture decodes right: no report skipped as faulty, no value past the range
// it is read in (the sign of a lying maximum), and a pen wherever the capture's dumps are the
// pen's (its "# dump: .../pen_*" sections). A capture holds no firmware string; `firmware` gives
// the one a source names for the model.
bool decodes_right(const std::filesystem::path& path, const DeviceTable& table, const std::string& firmware = {}) {
  const Recording r = load_recording(path.string());
  PenDecoder d(parse_descriptor(r.descriptor), {r.vendor, r.product, firmware}, table);
  std::size_t pen_dump_reports = 0, faulty = 0, pens = 0;
  for (const RecordedReport& report : r.reports) {
    PenSample s;
    const ReportStatus status = d.decode(report.bytes, report.time_us, s);
    faulty += status == ReportStatus::too_short || status == ReportStatus::unknown_id;
    pens += status == ReportStatus::pen;
  }
  std::ifstream in(path);
  bool in_pen_dump = false;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("# dump: ")) in_pen_dump = line.find("/pen_") != std::string::npos || line.find("/hid-stylus") != std::string::npos;
    pen_dump_reports += in_pen_dump && line.starts_with("E: ");
  }
  return faulty == 0 && d.range_faults().total() == 0 && (pen_dump_reports == 0 || pens > 0);
}

TEST(HidPenDecoder, TheShareOfCorpusCapturesThatDecodeRight) {
  const auto files = test::hid_corpus_files();
  if (files.empty()) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  const DeviceTable no_rows = DeviceTable::parse("", "none");
  // Firmware strings as OpenTabletDriver's Huion/HS610.json and Huion/New 1060 Plus.json match them.
  const std::map<std::string, std::string> firmware = {{"digimend_Huion_HS610_if0.hid", "HUION_T194_000000"},
                                                       {"digimend_Huion_New_1060_Plus_if0.hid", "HUION_T174_000000"}};
  std::size_t captures = 0, by_descriptor = 0, by_table = 0, by_table_and_firmware = 0;
  std::vector<std::string> wrong;
  for (const auto& file : files) {
    if (load_recording(file.string()).reports.empty()) continue;
    ++captures;
    const std::string name = file.filename().string();
    by_descriptor += decodes_right(file, no_rows);
    by_table += decodes_right(file, shipped_device_table());
    const auto named = firmware.find(name);
    const bool right = decodes_right(file, shipped_device_table(), named == firmware.end() ? "" : named->second);
    by_table_and_firmware += right;
    if (!right) wrong.push_back(name);
  }
  std::printf("hid corpus: %zu captures with reports decode right: %zu by their descriptors alone, %zu with the device table, "
              "%zu given the firmware strings a capture lacks\n",
              captures, by_descriptor, by_table, by_table_and_firmware);
  for (const std::string& name : wrong) std::printf("  not right: %s\n", name.c_str());
  EXPECT_EQ(captures, 34u);
  // Alone, the descriptors fail the XP-Pen G430's pressure and both Huion vendor-mode captures.
  EXPECT_EQ(by_descriptor, 30u);
  EXPECT_EQ(by_table, 31u);
  // The Huion W58 sends pressure 2048 against its descriptor's 2047; no source states its range.
  EXPECT_EQ(wrong, std::vector<std::string>{"digimend_Huion_W58_if1.hid"});
}

}  // namespace
}  // namespace sks::hid

namespace sks::hid {
namespace {

// The UC-Logic tablets whose own descriptors the kernel's hid-uclogic replaces (DIGImend's dumps
// hold those originals): each is read by the kernel's descriptor, its whole capture decodes, and
// the pen's area gets the physical size that descriptor gives.
TEST(HidPenDecoder, TheKernelsReplacementDescriptorsReadTheUcLogicCaptures) {
  if (!std::filesystem::is_directory(test::hid_corpus_dir())) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  const DeviceTable no_rows = DeviceTable::parse("", "none");
  for (const char* name : {"digimend_UC-Logic_PF1209_if0.hid", "digimend_UC-Logic_WP8060U_if0.hid", "digimend_UC-Logic_WP1062_if0.hid",
                           "digimend_UC-Logic_TWHL850_if0.hid", "digimend_UC-Logic_TWHA60_v1_if0.hid"}) {
    SCOPED_TRACE(name);
    const Recording r = load_recording((test::hid_corpus_dir() / name).string());
    const DeviceIdentity device{r.vendor, r.product, {}, r.descriptor.size()};
    PenDecoder by_kernel(parse_descriptor(r.descriptor), device);
    const PenDecoder as_is(parse_descriptor(r.descriptor), device, no_rows);
    ASSERT_NE(by_kernel.row(), nullptr);
    EXPECT_FALSE(by_kernel.row()->descriptor.empty());
    EXPECT_EQ(by_kernel.row()->descriptor_length, r.descriptor.size());
    ASSERT_TRUE(by_kernel.has_pen());
    std::printf("%s: X %.1f mm, Y %.1f mm by the kernel's descriptor; %.1f and %.1f by its own\n", name,
                by_kernel.pens().reports[0].x.length_mm, by_kernel.pens().reports[0].y.length_mm, as_is.pens().reports[0].x.length_mm,
                as_is.pens().reports[0].y.length_mm);
    std::size_t pens = 0;
    for (const RecordedReport& report : r.reports) {
      PenSample s;
      const ReportStatus status = by_kernel.decode(report.bytes, report.time_us, s);
      ASSERT_TRUE(status == ReportStatus::pen || status == ReportStatus::not_pen) << "line " << report.line;
      pens += status == ReportStatus::pen;
    }
    EXPECT_GT(pens, 0u);
    EXPECT_EQ(by_kernel.range_faults().total(), 0u);
    EXPECT_GT(by_kernel.pens().reports[0].x.length_mm, 0.0);
  }
  // Where the fix shows: the PF1209 (12 x 9 inches) and WP8060U (8 x 6) say no size of their own,
  // so their area's proportions were guessed from the logical ranges.
  const auto size_of = [&](const char* name, const DeviceTable& table) {
    const Recording r = load_recording((test::hid_corpus_dir() / name).string());
    const PenDecoder d(parse_descriptor(r.descriptor), {r.vendor, r.product, {}, r.descriptor.size()}, table);
    return std::pair{d.pens().reports[0].x.length_mm, d.pens().reports[0].y.length_mm};
  };
  EXPECT_EQ(size_of("digimend_UC-Logic_PF1209_if0.hid", no_rows), (std::pair{0.0, 0.0}));
  EXPECT_NEAR(size_of("digimend_UC-Logic_PF1209_if0.hid", shipped_device_table()).first, 304.8, 1e-9);
  EXPECT_NEAR(size_of("digimend_UC-Logic_PF1209_if0.hid", shipped_device_table()).second, 228.6, 1e-9);
  EXPECT_EQ(size_of("digimend_UC-Logic_WP8060U_if0.hid", no_rows), (std::pair{0.0, 0.0}));
  EXPECT_NEAR(size_of("digimend_UC-Logic_WP8060U_if0.hid", shipped_device_table()).first, 203.2, 1e-9);
}

}  // namespace
}  // namespace sks::hid
