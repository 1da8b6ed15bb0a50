#pragma once
// A track written as an input script (docs/input-script.md) that parses back to the very same
// events, device times included: a session recorded live becomes an editable test. Every line
// says all of its event (position, pressure, tilt, buttons, modifiers, `time MS`), so nothing
// depends on what carries over from the line before.

#include <string>
#include <string_view>

#include "engine/input/input_track.hpp"

namespace sks::input {

// `comment` opens the script, each of its lines after "# ". Throws ScriptError naming the tick
// and the event when an event has no script line that gives it back exactly (the script is
// parsed again and compared event by event before it is returned).
std::string write_script(const InputTrack& track, std::string_view comment, std::uint32_t tick_rate = 60);

}  // namespace sks::input
