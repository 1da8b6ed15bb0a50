// Any bytes as a report descriptor: a HidError or a layout, never a crash or a hang. The same bytes
// then go through the pen decoder as a report of every ID the layout has, and what it decodes must
// stay in range.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/hid_error.hpp"
#include "engine/hid/pen_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sks::hid;
  const std::span<const std::uint8_t> bytes(data, size);
  ReportLayout layout;
  try {
    layout = parse_descriptor(bytes);
  } catch (const HidError&) {
    return 0;
  }
  for (const Report& r : layout.reports)
    for (const Field& f : r.fields)
      if (f.bit_offset + static_cast<std::uint64_t>(f.bit_size) * f.count > r.bit_length) __builtin_trap();
  PenDecoder decoder(layout);
  std::vector<std::uint8_t> report(bytes.begin(), bytes.end());
  for (const PenReport& pen : decoder.pens().reports) {
    if (!report.empty()) report[0] = pen.report_id;
    PenSample s;
    if (decoder.decode(report, 0, s) != ReportStatus::pen) continue;
    if (!(s.x >= 0 && s.x <= 1 && s.y >= 0 && s.y <= 1 && s.pressure >= 0 && s.pressure <= 1)) __builtin_trap();
    if (!(std::abs(s.tilt_x) <= 90 && std::abs(s.tilt_y) <= 90)) __builtin_trap();
  }
  return 0;
}
