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
