#include "engine/hid/capture_track.hpp"

#include <limits>
#include <optional>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/hid_error.hpp"
#include "engine/hid/pen_decoder.hpp"

namespace sks::hid {

namespace {

std::string descriptor_place(const Recording& recording, const std::string& source) {
  return recording.descriptor_line == 0 ? source : source + ":" + std::to_string(recording.descriptor_line);
}

}  // namespace

ReportLayout parse_recorded_descriptor(const Recording& recording, const std::string& source) {
  try {
    return parse_descriptor(recording.descriptor);
  } catch (const HidError& e) {
    throw HidError(descriptor_place(recording, source) + ": report " + e.what());  // e: "descriptor byte N: ..."
  }
}

input::InputTrack capture_track(const Recording& recording, const PenMappingSettings& settings, std::uint32_t tick_rate,
                                const std::string& source, CaptureTrackSummary* summary, const input::SessionLength& longest) {
  const ReportLayout layout = parse_recorded_descriptor(recording, source);
  PenDecoder decoder(layout, {recording.vendor, recording.product, {}, recording.descriptor.size()});
  if (!decoder.has_pen()) throw HidError(descriptor_place(recording, source) + ": no pen in the report descriptor");
  PenEventMapper mapper(settings, tablet_shape(decoder.pens()));

  input::InputTrack track;
  std::vector<input::InputEvent> events;
  std::uint32_t tick = 0;
  std::size_t line = 0;  // of the report being read, for messages
  const auto emit = [&](const PenSample& sample) {
    events.clear();
    mapper.map(sample, events);
    // floor(time * rate / 10^6), exactly and without overflow.
    const std::uint64_t at = sample.time_us / 1000000u * tick_rate + sample.time_us % 1000000u * tick_rate / 1000000u;
    if (at >= longest.tick_limit(tick_rate)) throw HidError(source + ":" + std::to_string(line) + ": " + longest.past(at, tick_rate));
    if (at > tick) tick = static_cast<std::uint32_t>(at);
    for (input::InputEvent& e : events) {
      e.tick = tick;
      track.events.push_back(e);
    }
  };
  CaptureTrackSummary counts;
  for (const RecordedReport& report : recording.reports) {
    ++counts.reports;
    line = report.line;
    if (const std::optional<PenSample> leave = decoder.expire(report.time_us)) emit(*leave);
    PenSample sample;
    if (decoder.decode(report.bytes, report.time_us, sample) != ReportStatus::pen) continue;
    ++counts.pen_reports;
    emit(sample);
  }
  if (const std::optional<PenSample> leave = decoder.expire(std::numeric_limits<std::uint64_t>::max())) emit(*leave);
  track.tick_count = track.events.empty() ? 0 : tick + 1;
  if (summary != nullptr) *summary = counts;
  return track;
}

}  // namespace sks::hid
