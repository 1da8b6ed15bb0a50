#pragma once
// The simulation's random numbers: PCG32 (O'Neill), fully specified, so every compiler and
// library gives the same sequence. Its state lives in the World and is hashed and snapshotted.
// std:: distributions are implementation-defined and never used in the simulation.

#include <cstdint>

namespace sks {

class Prng {
 public:
  explicit constexpr Prng(std::uint64_t seed = 0x853C49E6748FEA9Bull, std::uint64_t stream = 0xDA3E39CB94B95BDBull)
      : increment_((stream << 1) | 1u) {
    next_u32();
    state_ += seed;
    next_u32();
  }

  constexpr std::uint32_t next_u32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + increment_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rotation = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rotation) | (xorshifted << ((32u - rotation) & 31u));
  }

  // Uniform in [0, 1) with 24 random bits: exact in float, the same everywhere.
  constexpr float next_unit_float() { return static_cast<float>(next_u32() >> 8) * (1.0f / 16777216.0f); }

  // Uniform in [0, bound) without modulo bias (Lemire's rejection on the low bits).
  constexpr std::uint32_t next_below(std::uint32_t bound) {
    if (bound == 0) return 0;
    const std::uint32_t threshold = (0u - bound) % bound;
    for (;;) {
      const std::uint32_t r = next_u32();
      if (r >= threshold) return r % bound;
    }
  }

  constexpr std::uint64_t state() const { return state_; }
  constexpr std::uint64_t increment() const { return increment_; }
  friend constexpr bool operator==(const Prng&, const Prng&) = default;

 private:
  std::uint64_t state_ = 0;
  std::uint64_t increment_;
};

}  // namespace sks
