#pragma once
// Word-wise hash for simulation state. Values are fed field by field (never raw struct bytes, whose
// padding is garbage); two 32-bit values share one 64-bit mixing step, which keeps small
// components at a few nanoseconds each. Not cryptographic: it detects divergence.

#include <bit>
#include <cstdint>

namespace sks {

class StateHasher {
 public:
  explicit constexpr StateHasher(std::uint64_t seed = 0) : state_(seed ^ 0x243F6A8885A308D3ull) {}

  constexpr void add_u32(std::uint32_t value) {
    if (has_half_) {
      mix((std::uint64_t{half_} << 32) | value);
      has_half_ = false;
    } else {
      half_ = value;
      has_half_ = true;
    }
  }

  constexpr void add_u64(std::uint64_t value) {
    if (!has_half_) {
      mix(value);
      return;
    }
    add_u32(static_cast<std::uint32_t>(value));
    add_u32(static_cast<std::uint32_t>(value >> 32));
  }

  // NaNs have many bit patterns that compare equal in meaning; hash them as one.
  static std::uint32_t canonical_bits(float value) {
    return value != value ? 0x7FC00000u : std::bit_cast<std::uint32_t>(value);
  }
  void add_f32(float value) { add_u32(canonical_bits(value)); }
  void add_f32_pair(float a, float b) {
    add_u64(canonical_bits(a) | (std::uint64_t{canonical_bits(b)} << 32));
  }
  void add_f64(double value) {
    add_u64(value != value ? 0x7FF8000000000000ull : std::bit_cast<std::uint64_t>(value));
  }

  constexpr std::uint64_t finish() const {
    std::uint64_t h = state_ ^ (count_ * 0x9E3779B97F4A7C15ull);
    if (has_half_) h = step(h, std::uint64_t{half_} | (1ull << 63));
    return avalanche(h);
  }

  // Without the final avalanche: for a value hash that is mixed again before it is used.
  constexpr std::uint64_t finish_unmixed() const {
    return has_half_ ? step(state_, std::uint64_t{half_} | (1ull << 63)) : state_;
  }

  static constexpr std::uint64_t combine(std::uint64_t a, std::uint64_t b) {
    return avalanche(step(a, b));
  }

  // The full 128-bit product folded to 64 bits (wyhash's "mum"): one multiply that spreads every
  // input bit over the whole result. Exact integer arithmetic: the same on every compiler.
  static constexpr std::uint64_t fold_multiply(std::uint64_t a, std::uint64_t b) {
    __extension__ using u128 = unsigned __int128;
    const u128 product = static_cast<u128>(a) * b;
    return static_cast<std::uint64_t>(product) ^ static_cast<std::uint64_t>(product >> 64);
  }

 private:
  constexpr void mix(std::uint64_t word) {
    state_ = step(state_, word);
    ++count_;
  }
  static constexpr std::uint64_t step(std::uint64_t h, std::uint64_t word) {
    return fold_multiply(h ^ word, 0x9E3779B97F4A7C15ull);
  }
  // MurmurHash3's fmix64: every input bit reaches every output bit.
  static constexpr std::uint64_t avalanche(std::uint64_t h) {
    h ^= h >> 33;
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
    h *= 0xC4CEB9FE1A85EC53ull;
    h ^= h >> 33;
    return h;
  }

  std::uint64_t state_;
  std::uint64_t count_ = 0;
  std::uint32_t half_ = 0;
  bool has_half_ = false;
};

}  // namespace sks
