// Any bytes given as an input script: a ScriptError or a track, never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/input/script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const sks::input::InputTrack track =
        sks::input::parse_script(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.txt");
    for (std::size_t i = 1; i < track.events.size(); ++i)
      if (track.events[i].tick < track.events[i - 1].tick) __builtin_trap();  // tracks are in tick order
  } catch (const sks::input::ScriptError&) {
  }
  return 0;
}
