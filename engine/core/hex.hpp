#pragma once
// Hashes print as 16 lower-case hex digits everywhere (CLI output, messages, tests).

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <string>

namespace sks {

inline std::string hex64(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, value);
  return text;
}

}  // namespace sks
