#pragma once
// The text input script (docs/input-script.md): one event per line, `at TICK DEVICE ACTION ...`.
// A script parses to the same InputTrack a journal decodes to, so it replays exactly as one.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/input/input_track.hpp"
#include "engine/input/session_length.hpp"

namespace sks::input {

// Thrown for a malformed script; what() reads "FILE:LINE: what is wrong".
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `source_name` names the script in messages; `tick_rate` dates events that give no `time`. Lines
// end in LF, CRLF or a lone CR alike. A tick `longest` or more into the session is refused, naming
// its line.
InputTrack parse_script(std::string_view text, std::string_view source_name, std::uint32_t tick_rate = 60,
                        const SessionLength& longest = {});

// A script file to play: as parse_script, and refused when it holds no event and no `end`
// (only blank lines and comments), which would play as nothing at all.
InputTrack load_script(const std::string& path, std::uint32_t tick_rate = 60, const SessionLength& longest = {});

// Throws ScriptError "NAME: ..." when `track` has nothing to play.
void require_something_to_play(const InputTrack& track, std::string_view source_name);

}  // namespace sks::input
