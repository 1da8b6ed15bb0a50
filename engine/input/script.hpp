#pragma once
// The text input script (docs/input-script.md): one event per line, `at TICK DEVICE ACTION ...`.
// A script parses to the same InputTrack a journal decodes to, so it replays exactly as one.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/input/input_track.hpp"

namespace sks::input {

// Thrown for a malformed script; what() reads "FILE:LINE: what is wrong".
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `source_name` names the script in messages; `tick_rate` dates events that give no `time`.
InputTrack parse_script(std::string_view text, std::string_view source_name, std::uint32_t tick_rate = 60);

InputTrack load_script(const std::string& path, std::uint32_t tick_rate = 60);

}  // namespace sks::input
