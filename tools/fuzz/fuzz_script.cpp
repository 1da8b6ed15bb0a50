// Any bytes given as an input script: a ScriptError or a track, never a crash or a hang; and a
// track that parsed is written as a script (`sketchstage script`) that parses back to the same
// events, since every event a script can make has a line that gives it back.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/input/script.hpp"
#include "engine/input/script_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const sks::input::InputTrack track =
        sks::input::parse_script(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.txt");
    for (std::size_t i = 1; i < track.events.size(); ++i)
      if (track.events[i].tick < track.events[i - 1].tick) __builtin_trap();  // tracks are in tick order
    try {
      sks::input::write_script(track, "fuzz");  // parses what it wrote and compares it, event by event
    } catch (const sks::input::ScriptError&) {
      __builtin_trap();  // a parsed event with no line that gives it back
    }
  } catch (const sks::input::ScriptError&) {
  }
  return 0;
}
