#pragma once
// The JSON pointer of a byte in JSON text, for faults the parser reports by byte or by token (a
// number beyond double range, say), so that they too are named where they are: glTF files,
// contour documents and gesture sets alike.

#include <cstddef>
#include <string>
#include <string_view>

namespace sks {

// The pointer of the value that byte `offset` lies in ("" for the document itself), assuming the
// text up to there is well formed.
std::string pointer_at(std::string_view text, std::size_t offset);

// The first place `token` stands alone as a value (not inside a string), or npos.
std::size_t find_value_token(std::string_view text, std::string_view token);

// About how many values the text holds (each element and member, and the document), counted in
// one pass without parsing (commas and opening brackets outside strings): what a JSON tree of it
// costs, for a limit checked before a reader builds one.
std::size_t json_value_count(std::string_view text);

// Why `text` is too large to build a JSON tree of, asked before a reader builds one ("N bytes;
// WHAT is at most M MiB", "about N JSON values; WHAT holds at most M"), or "" when it is not.
std::string json_over_limits(std::string_view text, std::size_t max_bytes, std::size_t max_values, std::string_view what);

// A member name as a JSON pointer writes it (RFC 6901: '~' and '/' as ~0 and ~1).
std::string json_pointer_token(std::string_view name);

// For a parser's "number overflow parsing '1e999'": the number's pointer and the fault
// ("/a/0: 1e999 is beyond the range of a number"), or "" when the text does not hold it.
std::string number_overflow_fault(std::string_view text, const std::string& what);

}  // namespace sks
