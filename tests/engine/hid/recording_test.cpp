#include "engine/hid/recording.hpp"

#include <gtest/gtest.h>

#include "engine/hid/hid_error.hpp"
#include "tests/support/hid_corpus.hpp"

namespace sks::hid {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_recording(text, "t.hid");
  } catch (const HidError& e) {
    return e.what();
  }
  return "no error";
}

TEST(HidRecording, ParsesEveryLineKind) {
  const Recording r = parse_recording(
      "# a comment\n"
      "N: Huion 580\r\n"
      "I: 3 256c 006e\n"
      "P: usb-0000:00:14.0-1/input0\n"
      "R: 4 05 0d 09 02\n"
      "\n"
      "E: 000001.000250 3 09 00 8c\n"
      "E: 000012.500000 0\n",
      "t.hid");
  EXPECT_EQ(r.name, "Huion 580");
  EXPECT_EQ(r.bus, 3);
  EXPECT_EQ(r.vendor, 0x256c);
  EXPECT_EQ(r.product, 0x006e);
  EXPECT_EQ(r.descriptor, (std::vector<std::uint8_t>{0x05, 0x0d, 0x09, 0x02}));
  ASSERT_EQ(r.reports.size(), 2u);
  EXPECT_EQ(r.reports[0].time_us, 1000250u);
  EXPECT_EQ(r.reports[0].bytes, (std::vector<std::uint8_t>{0x09, 0x00, 0x8c}));
  EXPECT_EQ(r.reports[0].line, 7u);
  EXPECT_EQ(r.reports[1].time_us, 12500000u);
  EXPECT_TRUE(r.reports[1].bytes.empty());
}

TEST(HidRecording, ErrorsNameTheFileTheLineAndTheFault) {
  EXPECT_EQ(error_of("N: x\nR: 2 05\n"), "t.hid:2: the stated length is 2 bytes but 1 follow");
  EXPECT_EQ(error_of("R: 1 05 0d\n"), "t.hid:1: more bytes than the stated length 1");
  EXPECT_EQ(error_of("R: 1 zz\n"), "t.hid:1: 'zz' is not a hex byte");
  EXPECT_EQ(error_of("E: 0.000001 1 00\n"), "t.hid:1: a report before the report descriptor (R: line)");
  EXPECT_EQ(error_of("R: 0\nE: 1.5 1 00\n"), "t.hid:2: timestamp '1.5' is not SECONDS.MICROS (six digits after the point)");
  EXPECT_EQ(error_of("R: 0\nR: 0\n"), "t.hid:2: a second report descriptor (one device per file)");
  EXPECT_EQ(error_of("X: 1\n"), "t.hid:1: unknown line type 'X:'");
  EXPECT_EQ(error_of("hello\n"), "t.hid:1: expected a line starting 'N:', 'I:', 'R:', 'E:' or '#'");
  EXPECT_EQ(error_of("I: 3 256c\n"), "t.hid:1: expected a hex product id at the end of the line");
  EXPECT_EQ(error_of("I: 3 256c 10000\n"), "t.hid:1: '10000' is not a hex product id");
  EXPECT_EQ(error_of("R: 5000\n"), "t.hid:1: '5000' is not a descriptor length");
  EXPECT_EQ(error_of("N: nothing else\n"), "t.hid: no report descriptor (R: line)");
  EXPECT_EQ(error_of("R: 0\nE: -1.000000 0\n"), "t.hid:2: timestamp '-1.000000' is not SECONDS.MICROS");
}

// The reader hands out one report at a time, as parse_recording holds them all.
TEST(HidRecordingReader, GivesTheReportsOneAtATime) {
  const std::string text = "N: pen\nI: 3 256c 006e\nR: 2 05 0d\n# a dump\nE: 000000.000100 2 09 0A\nE: 000000.000200 1 ff\n";
  RecordingReader reader(text, "t.hid");
  EXPECT_EQ(reader.header().name, "pen");
  EXPECT_EQ(reader.header().vendor, 0x256c);
  EXPECT_EQ(reader.header().descriptor, (std::vector<std::uint8_t>{0x05, 0x0d}));
  EXPECT_TRUE(reader.header().reports.empty());
  RecordingReader::Report report;
  ASSERT_TRUE(reader.next(report));
  EXPECT_EQ(report.time_us, 100u);
  EXPECT_EQ(std::vector<std::uint8_t>(report.bytes.begin(), report.bytes.end()), (std::vector<std::uint8_t>{0x09, 0x0a}));
  EXPECT_EQ(report.line, 5u);
  ASSERT_TRUE(reader.next(report));
  EXPECT_EQ(report.time_us, 200u);
  EXPECT_EQ(std::vector<std::uint8_t>(report.bytes.begin(), report.bytes.end()), std::vector<std::uint8_t>{0xff});
  EXPECT_FALSE(reader.next(report));
  EXPECT_FALSE(reader.next(report));
}

TEST(HidRecordingReader, AFaultIsThrownWhenItsLineIsReached) {
  RecordingReader reader("R: 0\nE: 000000.000001 1 01\nE: 000000.000002 1 0g\n", "t.hid");
  RecordingReader::Report report;
  ASSERT_TRUE(reader.next(report));
  EXPECT_EQ(report.bytes[0], 1);
  try {
    reader.next(report);
    FAIL() << "the bad byte was not refused";
  } catch (const HidError& e) {
    EXPECT_STREQ(e.what(), "t.hid:3: '0g' is not a hex byte");
  }
  EXPECT_THROW(RecordingReader("N: no descriptor\n", "t.hid"), HidError);
}

TEST(HidRecording, BytesThatWouldCutAMessageAreShownAsHex) {
  using namespace std::string_literals;
  EXPECT_EQ(error_of("R: 1 0\0\n"s), "t.hid:1: '0\\x00' is not a hex byte") << "a NUL ends no message";
  EXPECT_EQ(error_of("R: 0\nE: 1.0000\x1b" "0 0\n"s), "t.hid:2: timestamp '1.0000\\x1b0' is not SECONDS.MICROS");
  EXPECT_EQ(error_of("\x01: 1\n"s), "t.hid:1: unknown line type '\\x01:'");
}

TEST(HidRecording, FormatRoundTrips) {
  Recording r;
  r.name = "Pen";
  r.bus = 0x18;
  r.vendor = 0x056a;
  r.product = 0x5087;
  r.descriptor = {0x05, 0x0d};
  r.reports.push_back({3000001, {0x02, 0xff}, 0});
  const std::string text = format_recording(r);
  EXPECT_EQ(text, "N: Pen\nI: 18 056a 5087\nR: 2 05 0d\nE: 000003.000001 2 02 ff\n");
  const Recording back = parse_recording(text, "t.hid");
  EXPECT_EQ(back.descriptor, r.descriptor);
  ASSERT_EQ(back.reports.size(), 1u);
  EXPECT_EQ(back.reports[0].bytes, r.reports[0].bytes);
  EXPECT_EQ(back.reports[0].time_us, r.reports[0].time_us);
}

TEST(HidRecording, ACaptureIsToldFromAnInputScript) {
  EXPECT_TRUE(looks_like_recording("# made by hid-recorder\n\nN: Pen\nR: 2 05 0d\n"));
  EXPECT_TRUE(looks_like_recording("  R: 2 05 0d\r\n"));
  EXPECT_FALSE(looks_like_recording("# a script\nat 1 pen down 10 10\n"));
  EXPECT_FALSE(looks_like_recording("X: what\n"));
  EXPECT_FALSE(looks_like_recording(""));
  EXPECT_FALSE(looks_like_recording("# only comments\n"));
}

TEST(HidRecording, EveryCorpusFileParses) {
  const auto files = test::hid_corpus_files();
  if (files.empty()) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  std::size_t reports = 0;
  for (const auto& file : files) {
    const Recording r = load_recording(file.string());
    EXPECT_FALSE(r.descriptor.empty()) << file;
    reports += r.reports.size();
  }
  EXPECT_EQ(files.size(), 349u);
  EXPECT_EQ(reports, 213848u);
}

}  // namespace
}  // namespace sks::hid
