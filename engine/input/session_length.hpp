#pragma once
// The longest session an input may imply, checked before any of it is played: a 29-byte script
// can name tick 2^31 (414 days at 60 ticks a second, about 52 GB of journal). Scripts and pen
// captures are refused past it, naming the line; --max-hours asks for longer.

#include <cstdint>
#include <string>

namespace sks::input {

inline constexpr double default_longest_session_hours = 24.0;

struct SessionLength {
  double hours = default_longest_session_hours;

  // The first tick past the limit at `tick_rate`; never more than 2^31.
  std::uint32_t tick_limit(std::uint32_t tick_rate) const {
    const double ticks = hours * 3600.0 * tick_rate;
    return ticks >= 2147483648.0 ? 2147483648u : static_cast<std::uint32_t>(ticks);
  }
  // "tick T is 9942.1 hours in, past the longest session of 24 hours (--max-hours H allows longer)"
  std::string past(std::uint64_t tick, std::uint32_t tick_rate) const;
};

}  // namespace sks::input
