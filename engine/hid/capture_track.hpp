#pragma once
// A pen capture as session input: its reports go through the pen decoder (with the proximity
// timeout) and the pen mapping into InputEvents, each at the tick its capture time falls in
// (tick = floor(time * tick_rate), the capture's clock starting with the session, as a live
// sample that arrives during a tick's interval is taken by that tick), with the capture time as
// the device time. The result replays, records and verifies like a script's track.

#include <cstdint>
#include <string>

#include "engine/hid/pen_events.hpp"
#include "engine/hid/recording.hpp"
#include "engine/hid/report_layout.hpp"
#include "engine/input/input_track.hpp"
#include "engine/input/session_length.hpp"

namespace sks::hid {

struct CaptureTrackSummary {
  std::size_t reports = 0;      // E: lines
  std::size_t pen_reports = 0;  // decoded as pen samples
};

// The recording's report descriptor parsed; throws HidError "SOURCE:LINE: report descriptor
// byte N: ..." (LINE: the R: line, left out for a recording not read from a file).
ReportLayout parse_recorded_descriptor(const Recording& recording, const std::string& source);

// Throws HidError as parse_recorded_descriptor does for a descriptor that does not parse, and
// "SOURCE:LINE: no pen in the report descriptor" when there is nothing to draw with, and
// "SOURCE:LINE: tick T is ... past the longest session" for a report timed past `longest`. A report
// time that goes back (clocks do) is kept at the tick before it.
input::InputTrack capture_track(const Recording& recording, const PenMappingSettings& settings, std::uint32_t tick_rate,
                                const std::string& source, CaptureTrackSummary* summary = nullptr,
                                const input::SessionLength& longest = {});

}  // namespace sks::hid
