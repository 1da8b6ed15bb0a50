#pragma once
// Where values lie in JSON text, byte for byte, so that a save can replace one value and leave
// every other byte of the file as it was (its indentation, its key order, its numbers as
// written), and a load can keep a node's extras exactly as the file has them. The text is
// assumed well formed (it has been parsed already).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sks::gltf {

struct JsonSpan {
  std::size_t begin = 0;  // the value's first byte
  std::size_t end = 0;    // one past its last
};

// The value of member `key` of the object at `object`, or nothing.
std::optional<JsonSpan> find_member(std::string_view text, JsonSpan object, std::string_view key);

// The elements of the array at `array`, in order.
std::vector<JsonSpan> array_elements(std::string_view text, JsonSpan array);

// The whole document's value (leading and trailing whitespace left out).
JsonSpan document_span(std::string_view text);

// `text` with the value `member` of the object at `object` set to `value_json`: the old value's
// bytes replaced, or the member added after the last one, on a line of its own, indented as
// the others are, when the object is written on several lines.
std::string with_member(std::string_view text, JsonSpan object, std::string_view member, std::string_view value_json);

}  // namespace sks::gltf
