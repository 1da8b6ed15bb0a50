#pragma once
// What a file is, from its first bytes, for the commands that take a session's input: a file
// that is neither a journal, a capture nor an input script is named for what it is (a scene, an
// image, a document), not refused as a script with a bad first word.

#include <cstdint>
#include <span>
#include <string>

namespace sks::game {

// "a glTF scene (open it with sketchstage present)", ... ; empty when the bytes are none of the
// kinds this program knows.
std::string other_file_kind(std::span<const std::uint8_t> bytes);

}  // namespace sks::game
