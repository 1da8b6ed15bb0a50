// Any bytes as a hid-recorder capture made into session input, as `record --hid` makes it: a
// HidError, or a track whose events are in tick order, on the canvas, with strokes properly nested
// and no pressure out of a stroke, never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/hid/capture_track.hpp"
#include "engine/hid/hid_error.hpp"
#include "engine/hid/recording.hpp"

namespace {

// The track invariants the session and the journal writer rely on.
void check(const sks::input::InputTrack& track) {
  using sks::input::EventKind;
  bool touching = false;
  for (std::size_t i = 0; i < track.events.size(); ++i) {
    const sks::input::InputEvent& e = track.events[i];
    if (i > 0 && e.tick < track.events[i - 1].tick) __builtin_trap();
    if (e.tick >= track.tick_count) __builtin_trap();
    if (e.x < 0 || e.x > 1280 * 256 || e.y < 0 || e.y > 720 * 256) __builtin_trap();
    if (e.kind == EventKind::pen_down) {
      if (touching) __builtin_trap();
      touching = true;
    } else if (e.kind == EventKind::pen_up) {
      if (!touching) __builtin_trap();
      touching = false;
    } else if (e.kind == EventKind::pen_move) {
      if (!touching) __builtin_trap();
    } else if (e.kind == EventKind::pen_hover || e.kind == EventKind::pen_leave) {
      if (touching || e.pressure != 0) __builtin_trap();
    }
  }
  if (touching) __builtin_trap();  // the capture's end closes the last stroke
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sks::hid;
  try {
    const Recording recording = parse_recording(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.hid");
    check(capture_track(recording, {}, 60, "fuzz.hid"));
  } catch (const HidError&) {
  }
  return 0;
}
