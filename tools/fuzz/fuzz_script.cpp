// Any bytes given as an input script: a ScriptError or a track, never a crash or a hang; and a
// track that parsed is written as a script (`sketchstage script`) that parses back to the same
// events, since every event a script can make has a line that gives it back.

#include <cstddef>
#include <cstdint>
#include <string>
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
      const std::string written = sks::input::write_script(track, "fuzz");
      const sks::input::InputTrack back = sks::input::parse_script(written, "written.txt");
      if (back.events != track.events || back.tick_count != track.tick_count) __builtin_trap();
    } catch (const sks::input::ScriptError&) {
      __builtin_trap();  // a parsed event with no line that gives it back
    }
  } catch (const sks::input::ScriptError&) {
  }
  return 0;
}
