#include "engine/input/session_length.hpp"

#include <gtest/gtest.h>

namespace sks::input {
namespace {

TEST(SessionLength, TheDefaultIsADayOfTicks) {
  EXPECT_EQ(SessionLength{}.tick_limit(60), 24u * 3600u * 60u);
  EXPECT_EQ(SessionLength{0.5}.tick_limit(240), 1800u * 240u);
}

TEST(SessionLength, TheLimitNeverPassesTheLargestTickAScriptMayName) {
  EXPECT_EQ(SessionLength{9000.0}.tick_limit(1000), 2147483648u);
}

TEST(SessionLength, PastSaysHowFarInAndHowToAskForMore) {
  EXPECT_EQ(SessionLength{}.past(7776000, 60), "tick 7776000 is 36.0 hours in, past the longest session of 24 hours (--max-hours H allows longer)");
}

}  // namespace
}  // namespace sks::input
