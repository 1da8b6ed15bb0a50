#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "engine/core/atomic_file.hpp"
#include "engine/hid/capture_track.hpp"
#include "engine/hid/pen_decoder.hpp"
#include "engine/hid/recording.hpp"
#include "game/commands/commands.hpp"

namespace sks::game {

namespace {

const char* boolean(bool b) { return b ? "true" : "false"; }

// Printed in large blocks: a capture of a million reports is not held up by a write per line.
void flush(std::string& out) {
  std::fwrite(out.data(), 1, out.size(), stdout);
  out.clear();
}

// Numbers as printf's %u and %.Nf write them (std::to_chars is exact as printf is), without a
// format string to interpret for every field of every line.
void put(std::string& out, std::string_view text) { out.append(text); }

void put(std::string& out, std::uint64_t value) {
  char digits[24];
  out.append(digits, std::to_chars(digits, digits + sizeof digits, value).ptr);
}

void put_fixed(std::string& out, double value, int decimals) {
  char digits[64];
  const std::to_chars_result r = std::to_chars(digits, digits + sizeof digits, value, std::chars_format::fixed, decimals);
  out.append(digits, r.ec == std::errc() ? r.ptr : digits);
}

// Seconds with microsecond precision, as the capture stores them.
void put_seconds(std::string& out, std::uint64_t us) {
  put(out, us / 1000000u);
  char micros[8] = {'.', '0', '0', '0', '0', '0', '0', '0'};
  for (std::uint64_t rest = us % 1000000u, i = 6; i > 0; rest /= 10, --i) micros[i] = static_cast<char>('0' + rest % 10);
  out.append(micros, 7);
}

void append_json(std::string& out, const hid::PenSample& s) {
  put(out, "{\"t\":");
  put_seconds(out, s.time_us);
  put(out, ",\"pen\":true,\"report_id\":");
  put(out, std::uint64_t{s.report_id});
  put(out, ",\"x\":");
  put_fixed(out, s.x, 6);
  put(out, ",\"y\":");
  put_fixed(out, s.y, 6);
  put(out, ",\"pressure\":");
  put_fixed(out, s.pressure, 6);
  for (const auto& [name, on] : {std::pair{",\"tip\":", s.tip}, std::pair{",\"barrel\":", s.barrel}, std::pair{",\"barrel2\":", s.barrel2},
                                 std::pair{",\"eraser\":", s.eraser}, std::pair{",\"in_range\":", s.in_range}}) {
    put(out, name);
    put(out, boolean(on));
  }
  if (s.has_tilt) {
    put(out, ",\"tilt_x\":");
    put_fixed(out, s.tilt_x, 2);
    put(out, ",\"tilt_y\":");
    put_fixed(out, s.tilt_y, 2);
  }
  put(out, "}\n");
}

void append_text(std::string& out, const hid::PenSample& s) {
  put_seconds(out, s.time_us);
  put(out, " pen id ");
  put(out, std::uint64_t{s.report_id});
  put(out, " x ");
  put_fixed(out, s.x, 6);
  put(out, " y ");
  put_fixed(out, s.y, 6);
  put(out, " pressure ");
  put_fixed(out, s.pressure, 6);
  put(out, s.in_range ? " in-range" : " out");
  if (s.tip) put(out, " tip");
  if (s.barrel) put(out, " barrel");
  if (s.barrel2) put(out, " barrel2");
  if (s.eraser) put(out, " eraser");
  if (s.has_tilt) {
    put(out, " tilt ");
    put_fixed(out, s.tilt_x, 2);
    put(out, " ");
    put_fixed(out, s.tilt_y, 2);
  }
  put(out, "\n");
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

void append_json_skip(std::string& out, const hid::RecordedReport& report, hid::ReportStatus status) {
  put(out, "{\"t\":");
  put_seconds(out, report.time_us);
  put(out, ",\"pen\":false,\"why\":\"");
  put(out, skip_reason(status));
  put(out, "\",\"bytes\":");
  put(out, std::uint64_t{report.bytes.size()});
  if (!report.bytes.empty()) {
    put(out, ",\"report_id\":");
    put(out, std::uint64_t{report.bytes[0]});
  }
  put(out, "}\n");
}

void append_text_skip(std::string& out, const hid::RecordedReport& report, hid::ReportStatus status) {
  put_seconds(out, report.time_us);
  put(out, " ");
  put(out, hid::to_string(status));
  put(out, " (");
  put(out, std::uint64_t{report.bytes.size()});
  put(out, " bytes");
  if (!report.bytes.empty()) {
    put(out, ", id ");
    put(out, std::uint64_t{report.bytes[0]});
  }
  put(out, ")\n");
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
  std::string text = !decoder.has_pen()                   ? "no pen found"
                     : decoder.uclogic_v2()              ? "pen found, UC-Logic v2 mode"
                     : decoder.vendor_layout() != nullptr ? "pen found, vendor layout " + decoder.vendor_layout()->name
                                                          : "pen found";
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
  const hid::Recording recording = hid::load_recording(options.input_path);
  const hid::ReportLayout layout = hid::parse_recorded_descriptor(recording, options.input_path);
  std::optional<hid::DeviceTable> own_table;
  if (!options.device_table_path.empty()) own_table = read_device_table(options.device_table_path);
  const hid::DeviceTable& table = own_table ? *own_table : hid::shipped_device_table();
  hid::PenDecoder decoder(layout, {recording.vendor, recording.product, options.firmware}, table);
  ReportCounts counts;
  std::string out;
  for (const hid::RecordedReport& report : recording.reports) {
    hid::PenSample sample;
    const hid::ReportStatus status = decoder.decode(report.bytes, report.time_us, sample);
    counts.add(status);
    if (status == hid::ReportStatus::pen) options.json ? append_json(out, sample) : append_text(out, sample);
    else options.json ? append_json_skip(out, report, status) : append_text_skip(out, report, status);
    if (out.size() > 1 << 16) flush(out);
  }
  flush(out);
  std::fprintf(options.json ? stderr : stdout, "%s: %s; %s\n", options.input_path.c_str(), counts.summary().c_str(),
               device_text(decoder).c_str());
  return counts.faulty() > 0 ? hid_decode_skipped_reports : 0;
}

}  // namespace sks::game
