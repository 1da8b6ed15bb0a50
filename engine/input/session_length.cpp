#include "engine/input/session_length.hpp"

#include <cstdio>

namespace sks::input {

std::string SessionLength::past(std::uint64_t tick, std::uint32_t tick_rate) const {
  char text[200];
  std::snprintf(text, sizeof text, "tick %llu is %.1f hours in, past the longest session of %g hours (--max-hours H allows longer)",
                static_cast<unsigned long long>(tick), static_cast<double>(tick) / (3600.0 * tick_rate), hours);
  return text;
}

}  // namespace sks::input
