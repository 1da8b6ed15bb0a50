// Pen decoding throughput: raw reports through the parsed descriptor's pen layout and the pen
// decoder, per report as capture_track (and so `record --hid`) takes them: the proximity check,
// then the decode. The mapping onto the canvas is not included; items are reports.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/pen_decoder.hpp"
#include "engine/hid/recording.hpp"
#include "tests/support/hid_descriptors.hpp"

namespace sks::bench {
namespace {

using hid::DeviceIdentity;
using hid::PenSample;
using hid::RecordedReport;
using hid::Recording;
using hid::ReportStatus;

void put16(std::vector<std::uint8_t>& bytes, std::int64_t value) {
  bytes.push_back(static_cast<std::uint8_t>(value & 0xff));
  bytes.push_back(static_cast<std::uint8_t>((value >> 8) & 0xff));
}

// Strokes on the shipped digitizer pen (report 2, tests/support/hid_descriptors.hpp) at 200 Hz:
// a second of hover, then a loop drawn with a pressure swell and changing tilt, lifted, repeated.
// Varying values keep the branches as mixed as a real stroke's.
std::vector<RecordedReport> digitizer_strokes(std::size_t count) {
  std::vector<RecordedReport> reports(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double phase = static_cast<double>(i % 400) / 400.0;
    const bool touching = i % 400 >= 200;
    const double angle = 6.283185307179586 * phase;
    RecordedReport& r = reports[i];
    r.time_us = i * 5000;
    r.bytes = {0x02, static_cast<std::uint8_t>((touching ? 0x01 : 0x00) | 0x10 | (i % 97 == 0 ? 0x02 : 0x00))};
    put16(r.bytes, 16384 + static_cast<std::int64_t>(9000.0 * std::cos(angle)));
    put16(r.bytes, 16384 + static_cast<std::int64_t>(9000.0 * std::sin(angle)));
    put16(r.bytes, touching ? static_cast<std::int64_t>(4095.0 * std::sin(3.141592653589793 * (phase - 0.5) * 2.0)) : 0);
    put16(r.bytes, static_cast<std::int64_t>(4000.0 * std::cos(angle)));
    put16(r.bytes, static_cast<std::int64_t>(-3000.0 * std::sin(angle)));
  }
  return reports;
}

void decode_all(benchmark::State& state, const std::vector<std::uint8_t>& descriptor, const DeviceIdentity& device,
                const std::vector<RecordedReport>& reports) {
  hid::PenDecoder decoder(hid::parse_descriptor(descriptor), device);
  std::size_t pens = 0;
  for (auto _ : state) {
    for (const RecordedReport& report : reports) {
      benchmark::DoNotOptimize(decoder.expire(report.time_us));
      PenSample sample;
      if (decoder.decode(report.bytes, report.time_us, sample) == ReportStatus::pen) ++pens;
      benchmark::DoNotOptimize(sample);
    }
  }
  const std::int64_t decoded = state.iterations() * static_cast<std::int64_t>(reports.size());
  // A layout that found no pen would time only the refusal: show how many were pen samples.
  state.counters["pen_share"] = decoded > 0 ? static_cast<double>(pens) / static_cast<double>(decoded) : 0.0;
  state.SetItemsProcessed(decoded);
  state.SetLabel("items = reports");
}

void BM_HidDecodeDigitizerPen(benchmark::State& state) {
  decode_all(state, test::digitizer_pen, {}, digitizer_strokes(4000));
}
BENCHMARK(BM_HidDecodeDigitizerPen)->Unit(benchmark::kMicrosecond);

// A real capture: the Huion HS610 in its full-resolution mode, so every pen report also goes
// through the UC-Logic v2 rewrite; its pad reports are decoded (and refused) too.
void BM_HidDecodeHuionHs610Capture(benchmark::State& state) {
  const std::filesystem::path path =
      std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "../shared/data/hid/devices/uclogic_v2_Huion_HS610_if0.hid";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("no HID capture at ../shared/data/hid/devices/uclogic_v2_Huion_HS610_if0.hid");
    return;
  }
  const Recording recording = hid::load_recording(path.string());
  decode_all(state, recording.descriptor, {recording.vendor, recording.product, {}}, recording.reports);
}
BENCHMARK(BM_HidDecodeHuionHs610Capture)->Unit(benchmark::kMicrosecond);

// The device table is parsed on the first use of a tablet (hid decode, hid list, a session window):
// what that costs a command that starts.
void BM_DeviceTableParse(benchmark::State& state) {
  const std::string_view text = hid::shipped_device_table_text();
  for (auto _ : state) benchmark::DoNotOptimize(hid::DeviceTable::parse(text, "devices.txt").rows().size());
  state.counters["rows"] = static_cast<double>(hid::DeviceTable::parse(text, "devices.txt").rows().size());
}
BENCHMARK(BM_DeviceTableParse)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sks::bench
