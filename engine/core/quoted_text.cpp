#include "engine/core/quoted_text.hpp"

namespace sks {

std::string quote_word(std::string_view word, std::size_t longest) {
  constexpr char digits[] = "0123456789abcdef";
  std::string out = "'";
  for (std::size_t i = 0; i < word.size() && i < longest; ++i) {
    const auto byte = static_cast<unsigned char>(word[i]);
    if (byte < 0x20 || byte >= 0x7f) {
      out += "\\x";
      out += digits[byte >> 4];
      out += digits[byte & 15];
    } else {
      out += word[i];
    }
  }
  if (word.size() > longest) out += "...";
  return out + "'";
}

}  // namespace sks
