#pragma once
// The host's clock for stamping device reports, in microseconds, passed in as a function so that
// tests (and a capture, which counts from its start) choose where time comes from.

#include <chrono>
#include <cstdint>
#include <functional>

namespace sks::platform {

using HostClock = std::function<std::uint64_t()>;

// Monotonic: never goes back, unaffected by the wall clock being set.
inline std::uint64_t steady_clock_us() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

}  // namespace sks::platform
