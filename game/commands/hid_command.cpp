#include <algorithm>
#include <array>
#include <cinttypes>
#include <cstdio>
#include <string>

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

void append(std::string& out, const char* format, auto... values) {
  char line[384];
  const int n = std::snprintf(line, sizeof line, format, values...);
  out.append(line, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof line) - 1)));
}

// Times are seconds with microsecond precision, as the capture stores them.
#define SKS_SECONDS "%" PRIu64 ".%06" PRIu64

void append_json(std::string& out, const hid::PenSample& s) {
  append(out, "{\"t\":" SKS_SECONDS ",\"pen\":true,\"report_id\":%u,\"x\":%.6f,\"y\":%.6f,\"pressure\":%.6f,\"tip\":%s,\"barrel\":%s,"
              "\"barrel2\":%s,\"eraser\":%s,\"in_range\":%s",
         s.time_us / 1000000u, s.time_us % 1000000u, s.report_id, s.x, s.y, s.pressure, boolean(s.tip), boolean(s.barrel), boolean(s.barrel2),
         boolean(s.eraser), boolean(s.in_range));
  if (s.has_tilt) append(out, ",\"tilt_x\":%.2f,\"tilt_y\":%.2f", s.tilt_x, s.tilt_y);
  out += "}\n";
}

void append_text(std::string& out, const hid::PenSample& s) {
  append(out, SKS_SECONDS " pen id %u x %.6f y %.6f pressure %.6f%s%s%s%s%s", s.time_us / 1000000u, s.time_us % 1000000u, s.report_id,
         s.x, s.y, s.pressure,
         s.in_range ? " in-range" : " out", s.tip ? " tip" : "", s.barrel ? " barrel" : "", s.barrel2 ? " barrel2" : "",
         s.eraser ? " eraser" : "");
  if (s.has_tilt) append(out, " tilt %.2f %.2f", s.tilt_x, s.tilt_y);
  out += "\n";
}

// Why a report gave no pen sample, in a word for --json and in counts.
const char* skip_reason(const hid::RecordedReport& report, hid::ReportStatus status) {
  if (report.bytes.empty()) return "empty";
  switch (status) {
    case hid::ReportStatus::not_pen: return "not pen";
    case hid::ReportStatus::unknown_id: return "unknown id";
    case hid::ReportStatus::too_short: return "short";
    case hid::ReportStatus::pen: break;
  }
  return "pen";
}

void append_json_skip(std::string& out, const hid::RecordedReport& report, hid::ReportStatus status) {
  append(out, "{\"t\":" SKS_SECONDS ",\"pen\":false,\"why\":\"%s\",\"bytes\":%zu", report.time_us / 1000000u,
         report.time_us % 1000000u, skip_reason(report, status), report.bytes.size());
  if (!report.bytes.empty()) append(out, ",\"report_id\":%u", report.bytes[0]);
  out += "}\n";
}

void append_text_skip(std::string& out, const hid::RecordedReport& report, hid::ReportStatus status) {
  append(out, SKS_SECONDS " %s (%zu bytes", report.time_us / 1000000u, report.time_us % 1000000u, hid::to_string(status),
         report.bytes.size());
  if (!report.bytes.empty()) append(out, ", id %u", report.bytes[0]);
  out += ")\n";
}

// How many reports of each kind a decode met.
class SkipCounts {
 public:
  void add(hid::ReportStatus status) { ++counts_[static_cast<std::size_t>(status)]; }
  std::size_t faulty() const { return count(hid::ReportStatus::unknown_id) + count(hid::ReportStatus::too_short); }

  // "1200 reports: 1100 pen, 90 not pen, 10 short"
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

// "pen found, UC-Logic v2 mode; row 256c:* firmware HUION_* (Huion (UC-Logic v2 firmware))"
std::string device_text(const hid::PenDecoder& decoder) {
  std::string text = decoder.has_pen() ? (decoder.uclogic_v2() ? "pen found, UC-Logic v2 mode" : "pen found") : "no pen found";
  if (const hid::DeviceRow* row = decoder.row()) text += "; device table row " + row->match_text() + " (" + row->name + ": " + row->why + ")";
  return text;
}

}  // namespace

int run_hid_decode(const HidDecodeOptions& options) {
  const hid::Recording recording = hid::load_recording(options.input_path);
  const hid::ReportLayout layout = hid::parse_recorded_descriptor(recording, options.input_path);
  hid::PenDecoder decoder(layout, {recording.vendor, recording.product, options.firmware});
  SkipCounts counts;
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
