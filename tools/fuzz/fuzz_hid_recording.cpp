// Any bytes as a hid-recorder capture: a HidError or a recording whose reports all decode, with
// every pen value in range, never a crash or a hang.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/hid_error.hpp"
#include "engine/hid/pen_decoder.hpp"
#include "engine/hid/recording.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sks::hid;
  try {
    const Recording recording = parse_recording(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.hid");
    if (parse_recording(format_recording(recording), "again.hid").reports.size() != recording.reports.size()) __builtin_trap();
    PenDecoder decoder(parse_descriptor(recording.descriptor), {recording.vendor, recording.product, {}, recording.descriptor.size()});
    for (const RecordedReport& report : recording.reports) {
      decoder.expire(report.time_us);
      PenSample s;
      if (decoder.decode(report.bytes, report.time_us, s) != ReportStatus::pen) continue;
      if (!(s.x >= 0 && s.x <= 1 && s.y >= 0 && s.y <= 1 && s.pressure >= 0 && s.pressure <= 1)) __builtin_trap();
      if (!(std::abs(s.tilt_x) <= 90 && std::abs(s.tilt_y) <= 90)) __builtin_trap();
      if (s.tip && !s.in_range) __builtin_trap();
    }
  } catch (const HidError&) {
  }
  return 0;
}
