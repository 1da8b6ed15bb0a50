#pragma once
// The JSON pointer of a byte in JSON text, for faults the parser reports by byte or by token (a
// number beyond double range, say), so that they too are named where they are.

#include <cstddef>
#include <string>
#include <string_view>

namespace sks::gltf {

// The pointer of the value that byte `offset` lies in ("" for the document itself), assuming the
// text up to there is well formed.
std::string pointer_at(std::string_view text, std::size_t offset);

// The first place `token` stands alone as a value (not inside a string), or npos.
std::size_t find_value_token(std::string_view text, std::string_view token);

}  // namespace sks::gltf
