#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "engine/core/hex.hpp"
#include "engine/input/script.hpp"
#include "game/commands/commands.hpp"
#include "game/recording.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/session_input.hpp"

namespace sks::game {

namespace {

// "LEFT,TOP,RIGHT,BOTTOM" -> the tablet area; the ranges are checked by the mapping.
hid::TabletArea parse_area(const std::string& text) {
  hid::TabletArea a;
  std::istringstream in(text);
  char c1 = 0, c2 = 0, c3 = 0;
  if (!(in >> a.left >> c1 >> a.top >> c2 >> a.right >> c3 >> a.bottom) || c1 != ',' || c2 != ',' || c3 != ',' || !in.eof())
    throw std::runtime_error("--area '" + text + "' is not LEFT,TOP,RIGHT,BOTTOM (for example 0,0,0.5,0.5)");
  return a;
}

}  // namespace

int run_record(const RecordOptions& options) {
  if (options.script_path) {
    const input::InputTrack track = input::load_script(*options.script_path, tick_rate, {options.max_hours});
    const RecordingSummary summary = record_track(track, *options.script_path, options.out_path);
    std::printf("recorded %u ticks (%zu events) to %s, %llu bytes, final hash %s\n", summary.ticks, track.events.size(),
                options.out_path.c_str(), static_cast<unsigned long long>(summary.bytes), hex64(summary.final_hash).c_str());
    return 0;
  }
  hid::PenMappingSettings settings;
  if (options.area) settings.area = parse_area(*options.area);
  settings.pressure.softness = options.softness;
  const SessionInput input = load_capture_input(*options.hid_path, settings, {options.max_hours});
  const RecordingSummary summary = record_track(input.track, *options.hid_path, options.out_path);
  std::printf("recorded %u ticks (%zu events from %zu pen reports of %zu) to %s, %llu bytes, final hash %s\n", summary.ticks,
              input.track.events.size(), input.capture->pen_reports, input.capture->reports, options.out_path.c_str(),
              static_cast<unsigned long long>(summary.bytes), hex64(summary.final_hash).c_str());
  return 0;
}

}  // namespace sks::game
