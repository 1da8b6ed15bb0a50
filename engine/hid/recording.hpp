#pragma once
// A HID capture in hid-recorder text (the format of ../shared/data/hid and of `hid capture`):
//   N: name            I: bus vendor product (hex)     R: length descriptor-bytes (hex)
//   E: seconds.micros length report-bytes (hex)        # comment
// One device per file. Lines hid-recorder also writes but that carry nothing the decoder needs
// (P: physical path, D: device index) are accepted and skipped.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sks::hid {

struct RecordedReport {
  std::uint64_t time_us = 0;        // from the E: line's seconds.micros
  std::vector<std::uint8_t> bytes;  // as read from hidraw: the report ID first when the device uses IDs
  std::size_t line = 0;             // where it was in the file, for messages
};

struct Recording {
  std::string name;
  std::uint16_t bus = 0;
  std::uint16_t vendor = 0;
  std::uint16_t product = 0;
  std::vector<std::uint8_t> descriptor;
  std::size_t descriptor_line = 0;  // the R: line, for messages; 0 when not read from a file
  std::vector<RecordedReport> reports;
};

// A capture read one report at a time, so that a large one is decoded without holding its reports:
// the header (N:, I:, R:) is read as it opens, then next() gives each E: line's report in turn.
// Faults are thrown as parse_recording throws them, when the line that holds them is reached.
class RecordingReader {
 public:
  struct Report {
    std::uint64_t time_us = 0;
    std::span<const std::uint8_t> bytes;  // valid until the next call of next()
    std::size_t line = 0;
  };

  RecordingReader(std::string_view text, std::string_view source_name);

  // Name, ids and descriptor (no reports); N: and I: lines after the first report still count.
  const Recording& header() const { return header_; }
  // False once the text is read to its end.
  bool next(Report& report);

 private:
  bool read_line(Report& report);

  std::string_view text_;
  std::string_view source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  bool have_descriptor_ = false;
  Recording header_;
  std::vector<std::uint8_t> bytes_;  // the last report's
};

// Throws HidError "SOURCE:LINE: what is wrong" for any malformed line, a missing R: line, a second
// R: line (another device), or an E: line whose length disagrees with its bytes.
Recording parse_recording(std::string_view text, std::string_view source_name);

Recording load_recording(const std::string& path);

// The number (from 1) of the text's first line that is neither blank nor a # comment, and that line
// trimmed; number 0 when there is none.
struct ContentLine {
  std::size_t number = 0;
  std::string_view text;
};
ContentLine first_content_line(std::string_view text);

// True when the first content line starts with one of the line types above ("N:", "I:", "R:",
// "E:", "P:", "D:"): how a session input tells a capture from an input script, whose lines start
// with "at".
bool looks_like_recording(std::string_view text);

// The same text back (N:, I:, R:, then the E: lines); parse_recording(format_recording(r)) == r.
std::string format_recording(const Recording& recording);

}  // namespace sks::hid
