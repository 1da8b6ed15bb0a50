#include <cinttypes>
#include <cstdio>
#include <string>

#include "engine/hid/capture_track.hpp"
#include "engine/hid/pen_decoder.hpp"
#include "engine/hid/recording.hpp"
#include "game/commands/commands.hpp"

namespace sks::game {

namespace {

// Seconds with microsecond precision, as the capture stores them.
std::string seconds(std::uint64_t us) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%" PRIu64 ".%06" PRIu64, us / 1000000u, us % 1000000u);
  return buf;
}

const char* boolean(bool b) { return b ? "true" : "false"; }

void print_json(const hid::PenSample& s) {
  std::printf("{\"t\":%s,\"pen\":true,\"report_id\":%u,\"x\":%.6f,\"y\":%.6f,\"pressure\":%.6f,\"tip\":%s,\"barrel\":%s,"
              "\"barrel2\":%s,\"eraser\":%s,\"in_range\":%s",
              seconds(s.time_us).c_str(), s.report_id, s.x, s.y, s.pressure, boolean(s.tip), boolean(s.barrel),
              boolean(s.barrel2), boolean(s.eraser), boolean(s.in_range));
  if (s.has_tilt) std::printf(",\"tilt_x\":%.2f,\"tilt_y\":%.2f", s.tilt_x, s.tilt_y);
  std::printf("}\n");
}

void print_text(const hid::PenSample& s) {
  std::printf("%s pen id %u x %.6f y %.6f pressure %.6f%s%s%s%s%s", seconds(s.time_us).c_str(), s.report_id, s.x, s.y,
              s.pressure, s.in_range ? " in-range" : " out", s.tip ? " tip" : "", s.barrel ? " barrel" : "",
              s.barrel2 ? " barrel2" : "", s.eraser ? " eraser" : "");
  if (s.has_tilt) std::printf(" tilt %.2f %.2f", s.tilt_x, s.tilt_y);
  std::printf("\n");
}

}  // namespace

int run_hid_decode(const HidDecodeOptions& options) {
  const hid::Recording recording = hid::load_recording(options.input_path);
  const hid::ReportLayout layout = hid::parse_recorded_descriptor(recording, options.input_path);
  hid::PenDecoder decoder(layout, {recording.vendor, recording.product, {}});
  std::size_t pen = 0;
  for (const hid::RecordedReport& report : recording.reports) {
    hid::PenSample sample;
    const hid::ReportStatus status = decoder.decode(report.bytes, report.time_us, sample);
    if (status == hid::ReportStatus::pen) {
      ++pen;
      options.json ? print_json(sample) : print_text(sample);
    } else if (options.json) {
      std::printf("{\"t\":%s,\"pen\":false}\n", seconds(report.time_us).c_str());
    } else {
      std::printf("%s %s (%zu bytes%s)\n", seconds(report.time_us).c_str(), hid::to_string(status), report.bytes.size(),
                  report.bytes.empty() ? "" : (", id " + std::to_string(report.bytes[0])).c_str());
    }
  }
  std::fprintf(options.json ? stderr : stdout, "decoded %zu reports, %zu pen reports (%s)\n", recording.reports.size(), pen,
               decoder.has_pen() ? (decoder.uclogic_v2() ? "pen found, UC-Logic v2 mode" : "pen found") : "no pen found");
  return 0;
}

}  // namespace sks::game
