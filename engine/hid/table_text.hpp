#pragma once
// The words of the device table's lines (assets/tablets/devices.txt): what its row and layout
// readers share.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "engine/core/hex.hpp"

namespace sks::hid::table_text {

inline std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Apart by blanks.
inline std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  while (!(s = trimmed(s)).empty()) {
    const std::size_t end = std::min(s.find_first_of(" \t"), s.size());
    out.push_back(s.substr(0, end));
    s.remove_prefix(end);
  }
  return out;
}

// Apart by `separator`, each part trimmed, empty parts dropped.
inline std::vector<std::string_view> parts(std::string_view s, char separator) {
  std::vector<std::string_view> out;
  for (;;) {
    const std::size_t end = std::min(s.find(separator), s.size());
    if (const std::string_view part = trimmed(s.substr(0, end)); !part.empty()) out.push_back(part);
    if (end == s.size()) return out;
    s.remove_prefix(end + 1);
  }
}

// Two hex digits, such as 0d.
inline std::optional<std::uint8_t> hex_byte(std::string_view text) {
  const int high = text.size() == 2 ? hex_digit(text[0]) : -1;
  const int low = text.size() == 2 ? hex_digit(text[1]) : -1;
  if (high < 0 || low < 0) return std::nullopt;
  return static_cast<std::uint8_t>(high << 4 | low);
}

}  // namespace sks::hid::table_text
