#pragma once
// A word from a file as an error message shows it: in quotes, bytes other than printable ASCII as
// \xNN (a NUL or a line break would cut or split the message), a long one cut after `longest`
// bytes, so that a binary file still gets a short, one-line message.

#include <cstddef>
#include <string>
#include <string_view>

namespace sks {

std::string quote_word(std::string_view word, std::size_t longest = 40);

}  // namespace sks
