#include "engine/core/state_hasher.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace sks {
namespace {

std::uint64_t hash_of(std::initializer_list<std::uint32_t> words) {
  StateHasher h;
  for (const std::uint32_t w : words) h.add_u32(w);
  return h.finish();
}

TEST(StateHasher, OrderLengthAndValueAllMatter) {
  EXPECT_NE(hash_of({1, 2}), hash_of({2, 1}));
  EXPECT_NE(hash_of({1, 2}), hash_of({1, 2, 0}));
  EXPECT_NE(hash_of({1}), hash_of({1, 0}));
  EXPECT_NE(hash_of({}), hash_of({0}));
  EXPECT_EQ(hash_of({7, 8, 9}), hash_of({7, 8, 9}));
}

TEST(StateHasher, SingleBitFlipsChangeAboutHalfTheOutputBits) {
  int total_changed_bits = 0;
  for (int bit = 0; bit < 32; ++bit) {
    const std::uint64_t a = hash_of({0x12345678u, 0u});
    const std::uint64_t b = hash_of({0x12345678u ^ (1u << bit), 0u});
    total_changed_bits += __builtin_popcountll(a ^ b);
  }
  EXPECT_GT(total_changed_bits, 32 * 20);
  EXPECT_LT(total_changed_bits, 32 * 44);
}

TEST(StateHasher, AllNaNsHashAlikeButSignedZerosDiffer) {
  StateHasher a;
  StateHasher b;
  a.add_f32(std::numeric_limits<float>::quiet_NaN());
  b.add_f32(-std::numeric_limits<float>::signaling_NaN());
  EXPECT_EQ(a.finish(), b.finish());
  StateHasher plus;
  StateHasher minus;
  plus.add_f32(0.0f);
  minus.add_f32(-0.0f);
  EXPECT_NE(plus.finish(), minus.finish());
}

TEST(StateHasher, SeedSeparatesDomains) {
  StateHasher a(1);
  StateHasher b(2);
  a.add_u64(42);
  b.add_u64(42);
  EXPECT_NE(a.finish(), b.finish());
}

}  // namespace
}  // namespace sks
