#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/mapped_file.hpp"
#include "engine/hid/capture_track.hpp"
#include "engine/hid/pen_decoder.hpp"
#include "engine/hid/recording.hpp"
#include "game/commands/commands.hpp"

namespace sks::game {

namespace {

// Lines are made in one block and printed when it is full: a capture of a million reports is held
// up neither by a write per line nor by a growing string's checks for every field.
class Output {
 public:
  Output() : buffer_(block + max_line) {}
  ~Output() { flush(); }
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;

  // A literal: its length known here, the copy inlined.
  template <std::size_t N>
  void put(const char (&text)[N]) {
    std::memcpy(buffer_.data() + size_, text, N - 1);
    size_ += N - 1;
  }
  void put(std::string_view text) {
    std::memcpy(buffer_.data() + size_, text.data(), text.size());
    size_ += text.size();
  }
  // Numbers as printf's %u and %.Nf write them (std::to_chars is exact as printf is), without a
  // format string to interpret for every field of every line.
  void put(std::uint64_t value) { size_ = static_cast<std::size_t>(std::to_chars(at(), end(), value).ptr - buffer_.data()); }
  void put_fixed(double value, int decimals) {
    const std::to_chars_result r = std::to_chars(at(), end(), value, std::chars_format::fixed, decimals);
    if (r.ec == std::errc()) size_ = static_cast<std::size_t>(r.ptr - buffer_.data());
  }
  // Seconds with microsecond precision, as the capture stores them.
  void put_seconds(std::uint64_t us) {
    put(us / 1000000u);
    char micros[7] = {'.', '0', '0', '0', '0', '0', '0'};
    for (std::uint64_t rest = us % 1000000u, i = 6; i > 0; rest /= 10, --i) micros[i] = static_cast<char>('0' + rest % 10);
    put(std::string_view(micros, 7));
  }
  // After each line: a line is far shorter than max_line, so the next always fits.
  void end_line() {
    if (size_ >= block) flush();
  }
  void flush() {
    std::fwrite(buffer_.data(), 1, size_, stdout);
    size_ = 0;
  }

 private:
  static constexpr std::size_t block = 1 << 16;
  static constexpr std::size_t max_line = 4096;
  char* at() { return buffer_.data() + size_; }
  char* end() { return buffer_.data() + buffer_.size(); }

  std::vector<char> buffer_;
  std::size_t size_ = 0;
};

void append_json(Output& out, const hid::PenSample& s) {
  out.put("{\"t\":");
  out.put_seconds(s.time_us);
  out.put(",\"pen\":true,\"report_id\":");
  out.put(std::uint64_t{s.report_id});
  out.put(",\"x\":");
  out.put_fixed(s.x, 6);
  out.put(",\"y\":");
  out.put_fixed(s.y, 6);
  out.put(",\"pressure\":");
  out.put_fixed(s.pressure, 6);
  for (const auto& [name, on] : {std::pair{",\"tip\":", s.tip}, std::pair{",\"barrel\":", s.barrel}, std::pair{",\"barrel2\":", s.barrel2},
                                 std::pair{",\"eraser\":", s.eraser}, std::pair{",\"in_range\":", s.in_range}}) {
    out.put(name);
    on ? out.put("true") : out.put("false");
  }
  if (s.has_tilt) {
    out.put(",\"tilt_x\":");
    out.put_fixed(s.tilt_x, 2);
    out.put(",\"tilt_y\":");
    out.put_fixed(s.tilt_y, 2);
  }
  out.put("}\n");
  out.end_line();
}

void append_text(Output& out, const hid::PenSample& s) {
  out.put_seconds(s.time_us);
  out.put(" pen id ");
  out.put(std::uint64_t{s.report_id});
  out.put(" x ");
  out.put_fixed(s.x, 6);
  out.put(" y ");
  out.put_fixed(s.y, 6);
  out.put(" pressure ");
  out.put_fixed(s.pressure, 6);
  out.put(s.in_range ? " in-range" : " out");
  if (s.tip) out.put(" tip");
  if (s.barrel) out.put(" barrel");
  if (s.barrel2) out.put(" barrel2");
  if (s.eraser) out.put(" eraser");
  if (s.has_tilt) {
    out.put(" tilt ");
    out.put_fixed(s.tilt_x, 2);
    out.put(" ");
    out.put_fixed(s.tilt_y, 2);
  }
  out.put("\n");
  out.end_line();
}

// Why a report gave no pen sample, in a word for --json: the decoder's reason (an empty report is short).
const char* skip_reason(hid::ReportStatus status) {
  switch (status) {
    case hid::ReportStatus::not_pen: return "not pen";
    case hid::ReportStatus::unknown_id: return "unknown id";
    case hid::ReportStatus::too_short: return "short";
    case hid::ReportStatus::pen: break;
  }
  return "pen";
}

void append_json_skip(Output& out, const hid::RecordingReader::Report& report, hid::ReportStatus status) {
  out.put("{\"t\":");
  out.put_seconds(report.time_us);
  out.put(",\"pen\":false,\"why\":\"");
  out.put(skip_reason(status));
  out.put("\",\"bytes\":");
  out.put(std::uint64_t{report.bytes.size()});
  if (!report.bytes.empty()) {
    out.put(",\"report_id\":");
    out.put(std::uint64_t{report.bytes[0]});
  }
  out.put("}\n");
  out.end_line();
}

void append_text_skip(Output& out, const hid::RecordingReader::Report& report, hid::ReportStatus status) {
  out.put_seconds(report.time_us);
  out.put(" ");
  out.put(hid::to_string(status));
  out.put(" (");
  out.put(std::uint64_t{report.bytes.size()});
  out.put(" bytes");
  if (!report.bytes.empty()) {
    out.put(", id ");
    out.put(std::uint64_t{report.bytes[0]});
  }
  out.put(")\n");
  out.end_line();
}

// How many reports of each kind a decode met.
class ReportCounts {
 public:
  void add(hid::ReportStatus status) { ++counts_[static_cast<std::size_t>(status)]; }
  std::size_t faulty() const { return count(hid::ReportStatus::unknown_id) + count(hid::ReportStatus::too_short); }

  // "1200 reports: 1100 pen, 90 not pen (pad, mouse or keyboard), 10 too short"
  std::string summary() const {
    std::size_t total = 0;
    for (const std::size_t n : counts_) total += n;
    std::string text = std::to_string(total) + (total == 1 ? " report: " : " reports: ") + std::to_string(count(hid::ReportStatus::pen)) + " pen";
    const auto add = [&](hid::ReportStatus s, const char* what) {
      if (count(s) > 0) text += ", " + std::to_string(count(s)) + " " + what;
    };
    add(hid::ReportStatus::not_pen, "not pen (pad, mouse or keyboard)");
    add(hid::ReportStatus::too_short, "too short");
    add(hid::ReportStatus::unknown_id, "with an unknown report ID");
    return text;
  }

 private:
  std::size_t count(hid::ReportStatus s) const { return counts_[static_cast<std::size_t>(s)]; }
  std::array<std::size_t, 4> counts_{};
};

// "pen found, UC-Logic v2 mode; device table row 256c:* firmware HUION_* (NAME: WHY)"
std::string device_text(const hid::PenDecoder& decoder) {
  const std::string reading = decoder.reading();
  std::string text = !decoder.has_pen() ? "no pen found" : reading.empty() ? "pen found" : "pen found, " + reading;
  if (const hid::DeviceRow* row = decoder.row()) text += "; device table row " + row->match_text() + " (" + row->name + ": " + row->why + ")";
  const hid::RangeFaults& past = decoder.range_faults();
  if (past.total() > 0)
    text += "; values past the range read (clamped): X " + std::to_string(past.x) + ", Y " + std::to_string(past.y) + ", pressure " +
            std::to_string(past.pressure);
  return text;
}

hid::DeviceTable read_device_table(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  return hid::DeviceTable::parse(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

}  // namespace

int run_hid_decode(const HidDecodeOptions& options) {
  // Read a report at a time: a capture of millions of reports is never held as reports.
  const MappedFile file(options.input_path);
  hid::RecordingReader reader(file.text(), options.input_path);
  const hid::Recording& recording = reader.header();
  const hid::ReportLayout layout = hid::parse_recorded_descriptor(recording, options.input_path);
  std::optional<hid::DeviceTable> own_table;
  if (!options.device_table_path.empty()) own_table = read_device_table(options.device_table_path);
  const hid::DeviceTable& table = own_table ? *own_table : hid::shipped_device_table();
  hid::PenDecoder decoder(layout, {recording.vendor, recording.product, options.firmware, recording.descriptor.size()}, table);
  ReportCounts counts;
  Output out;
  hid::RecordingReader::Report report;
  while (reader.next(report)) {
    hid::PenSample sample;
    const hid::ReportStatus status = decoder.decode(report.bytes, report.time_us, sample);
    counts.add(status);
    if (status == hid::ReportStatus::pen) options.json ? append_json(out, sample) : append_text(out, sample);
    else options.json ? append_json_skip(out, report, status) : append_text_skip(out, report, status);
  }
  out.flush();
  std::fprintf(options.json ? stderr : stdout, "%s: %s; %s\n", options.input_path.c_str(), counts.summary().c_str(),
               device_text(decoder).c_str());
  return counts.faulty() > 0 ? hid_decode_skipped_reports : 0;
}

}  // namespace sks::game
