#include "engine/hid/recording.hpp"

#include <algorithm>
#include <charconv>
#include <cinttypes>
#include <cstdio>

#include "engine/core/atomic_file.hpp"
#include "engine/core/hex.hpp"
#include "engine/core/quoted_text.hpp"
#include "engine/hid/hid_error.hpp"

namespace sks::hid {

namespace {

// The kernel's limits (HID_MAX_DESCRIPTOR_SIZE, HID_MAX_BUFFER_SIZE): anything larger is not from a device.
constexpr std::size_t max_descriptor_bytes = 4096;
constexpr std::size_t max_report_bytes = 16384;

class LineReader {
 public:
  LineReader(std::string_view line, std::string_view source, std::size_t number)
      : line_(line), source_(source), number_(number) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw HidError(std::string(source_) + ":" + std::to_string(number_) + ": " + what);
  }

  bool at_end() {
    skip_blanks();
    return pos_ >= line_.size();
  }

  std::string_view word(const char* what) {
    skip_blanks();
    const std::size_t start = pos_;
    while (pos_ < line_.size() && line_[pos_] != ' ' && line_[pos_] != '\t') ++pos_;
    if (start == pos_) fail(std::string("expected ") + what + " at the end of the line");
    return line_.substr(start, pos_ - start);
  }

  std::uint64_t number(const char* what, int base, std::uint64_t max) {
    const std::string_view w = word(what);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value, base);
    if (ec != std::errc() || end != w.data() + w.size() || value > max)
      fail(quote_word(w) + " is not " + what);
    return value;
  }

  // `count` hex bytes into `out`, then nothing else on the line.
  void bytes(std::uint64_t count, std::vector<std::uint8_t>& out) {
    out.resize(count);
    std::size_t read = 0;
    while (!at_end()) {
      if (read == count) fail("more bytes than the stated length " + std::to_string(count));
      out[read++] = hex_pair();
    }
    if (read != count) fail("the stated length is " + std::to_string(count) + " bytes but " + std::to_string(read) + " follow");
  }

  // Two hex digits and a blank or the end (nearly every byte of a capture); anything else is
  // read as a word, to be refused with its text.
  std::uint8_t hex_pair() {
    if (pos_ + 2 <= line_.size() && (pos_ + 2 == line_.size() || line_[pos_ + 2] == ' ' || line_[pos_ + 2] == '\t')) {
      const int high = hex_digit(line_[pos_]);
      const int low = hex_digit(line_[pos_ + 1]);
      if (high >= 0 && low >= 0) {
        pos_ += 2;
        return static_cast<std::uint8_t>(high << 4 | low);
      }
    }
    return static_cast<std::uint8_t>(number("a hex byte", 16, 0xff));
  }

  std::string_view rest() {
    skip_blanks();
    return line_.substr(pos_);
  }

 private:
  void skip_blanks() {
    while (pos_ < line_.size() && (line_[pos_] == ' ' || line_[pos_] == '\t')) ++pos_;
  }

  std::string_view line_;
  std::string_view source_;
  std::size_t number_;
  std::size_t pos_ = 0;
};

// "SECONDS.MICROS" with exactly six digits after the point, as hid-recorder writes it.
std::uint64_t parse_time(LineReader& reader) {
  const std::string_view w = reader.word("a timestamp");
  const std::size_t dot = w.find('.');
  if (dot == std::string_view::npos || w.size() - dot - 1 != 6 || dot == 0 || dot > 12)
    reader.fail("timestamp " + quote_word(w) + " is not SECONDS.MICROS (six digits after the point)");
  std::uint64_t seconds = 0;
  std::uint64_t micros = 0;
  const auto a = std::from_chars(w.data(), w.data() + dot, seconds);
  const auto b = std::from_chars(w.data() + dot + 1, w.data() + w.size(), micros);
  if (a.ec != std::errc() || a.ptr != w.data() + dot || b.ec != std::errc() || b.ptr != w.data() + w.size())
    reader.fail("timestamp " + quote_word(w) + " is not SECONDS.MICROS");
  return seconds * 1000000u + micros;
}

// The line that starts at `pos` (without its '\n'); `pos` moves past it.
std::string_view next_line(std::string_view text, std::size_t& pos) {
  std::size_t end = text.find('\n', pos);
  if (end == std::string_view::npos) end = text.size();
  const std::string_view line = text.substr(pos, end - pos);
  pos = end + 1;
  return line;
}

}  // namespace

RecordingReader::RecordingReader(std::string_view text, std::string_view source_name) : text_(text), source_(source_name) {
  // The header ends where the first report starts; that line is left for next().
  Report none;
  while (pos_ < text_.size() && !(have_descriptor_ && text_.substr(pos_).starts_with("E:"))) read_line(none);
  if (!have_descriptor_) throw HidError(std::string(source_) + ": no report descriptor (R: line)");
}

bool RecordingReader::next(Report& report) {
  while (pos_ < text_.size())
    if (read_line(report)) return true;
  return false;
}

// One line of the text; true when it was a report (E: line), then in `report`.
bool RecordingReader::read_line(Report& report) {
  std::string_view line = next_line(text_, pos_);
  ++line_;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.empty() || line[0] == '#') return false;
  LineReader reader(line, source_, line_);
  if (line.size() < 2 || line[1] != ':') reader.fail("expected a line starting 'N:', 'I:', 'R:', 'E:' or '#'");
  const char kind = line[0];
  LineReader body(line.substr(2), source_, line_);
  switch (kind) {
    case 'N':
      header_.name = std::string(body.rest());
      return false;
    case 'I':
      header_.bus = static_cast<std::uint16_t>(body.number("a hex bus number", 16, 0xffff));
      header_.vendor = static_cast<std::uint16_t>(body.number("a hex vendor id", 16, 0xffff));
      header_.product = static_cast<std::uint16_t>(body.number("a hex product id", 16, 0xffff));
      if (!body.at_end()) body.fail("unexpected " + quote_word(body.rest()) + " after the product id");
      return false;
    case 'R': {
      if (have_descriptor_) body.fail("a second report descriptor (one device per file)");
      const std::uint64_t length = body.number("a descriptor length", 10, max_descriptor_bytes);
      body.bytes(length, header_.descriptor);
      header_.descriptor_line = line_;
      have_descriptor_ = true;
      return false;
    }
    case 'E': {
      if (!have_descriptor_) body.fail("a report before the report descriptor (R: line)");
      report.time_us = parse_time(body);
      const std::uint64_t length = body.number("a report length", 10, max_report_bytes);
      body.bytes(length, bytes_);
      report.bytes = bytes_;
      report.line = line_;
      return true;
    }
    case 'P':
    case 'D':
      return false;
    default:
      reader.fail("unknown line type " + quote_word(std::string(1, kind) + ":"));
  }
}

Recording parse_recording(std::string_view text, std::string_view source_name) {
  RecordingReader reader(text, source_name);
  std::vector<RecordedReport> reports;
  // A capture is nearly all reports: room for one a line, so that a long one is not copied as it grows.
  reports.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  RecordingReader::Report report;
  while (reader.next(report)) reports.push_back({report.time_us, {report.bytes.begin(), report.bytes.end()}, report.line});
  Recording recording = reader.header();
  recording.reports = std::move(reports);
  return recording;
}

Recording load_recording(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  return parse_recording(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

ContentLine first_content_line(std::string_view text) {
  std::size_t pos = 0;
  for (std::size_t number = 1; pos < text.size(); ++number) {
    std::string_view line = next_line(text, pos);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    if (!line.empty() && line[0] != '#') return {number, line};
  }
  return {};
}

bool looks_like_recording(std::string_view text) {
  const ContentLine first = first_content_line(text);
  return first.text.size() >= 2 && first.text[1] == ':' && std::string_view("NIREPD").find(first.text[0]) != std::string_view::npos;
}

std::string format_recording(const Recording& recording) {
  std::string out;
  char buf[64];
  const auto append_bytes = [&](const std::vector<std::uint8_t>& bytes) {
    std::snprintf(buf, sizeof buf, "%zu", bytes.size());
    out += buf;
    for (const std::uint8_t b : bytes) {
      std::snprintf(buf, sizeof buf, " %02x", b);
      out += buf;
    }
    out += '\n';
  };
  out += "N: " + recording.name + "\n";
  std::snprintf(buf, sizeof buf, "I: %x %04x %04x\n", recording.bus, recording.vendor, recording.product);
  out += buf;
  out += "R: ";
  append_bytes(recording.descriptor);
  for (const RecordedReport& report : recording.reports) {
    std::snprintf(buf, sizeof buf, "E: %06" PRIu64 ".%06" PRIu64 " ", report.time_us / 1000000u, report.time_us % 1000000u);
    out += buf;
    append_bytes(report.bytes);
  }
  return out;
}

}  // namespace sks::hid
