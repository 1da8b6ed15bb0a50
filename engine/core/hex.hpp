#pragma once
// Hashes print as 16 lower-case hex digits everywhere (CLI output, messages, tests); bytes as
// pairs of them, spaced, as hid-recorder writes reports.

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

namespace sks {

inline std::string hex64(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, value);
  return text;
}

// 0 to 15 for a hex digit of either case; -1 for anything else.
inline int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

inline std::string hex_bytes(std::span<const std::uint8_t> bytes) {
  std::string text;
  char pair[4];
  for (const std::uint8_t b : bytes) {
    std::snprintf(pair, sizeof pair, text.empty() ? "%02x" : " %02x", b);
    text += pair;
  }
  return text;
}

}  // namespace sks
