#include "engine/core/prng.hpp"

#include <array>

#include <gtest/gtest.h>

namespace sks {
namespace {

TEST(Prng, MatchesThePcg32ReferenceSequence) {
  // pcg32-demo: pcg32_srandom_r(&rng, 42u, 54u), first six outputs.
  Prng prng(42u, 54u);
  const std::array<std::uint32_t, 6> expected{0xa15c02b7u, 0x7b47f409u, 0xba1d3330u,
                                              0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
  for (const std::uint32_t value : expected) EXPECT_EQ(prng.next_u32(), value);
}

TEST(Prng, UnitFloatsStayInRangeAndBoundedDrawsBelowTheBound) {
  Prng prng(7);
  for (int i = 0; i < 10000; ++i) {
    const float f = prng.next_unit_float();
    ASSERT_GE(f, 0.0f);
    ASSERT_LT(f, 1.0f);
    ASSERT_LT(prng.next_below(10), 10u);
  }
  EXPECT_EQ(prng.next_below(0), 0u);
}

TEST(Prng, CopiesContinueIdentically) {
  Prng a(99);
  a.next_u32();
  Prng b = a;
  EXPECT_EQ(a, b);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u32(), b.next_u32());
}

}  // namespace
}  // namespace sks
