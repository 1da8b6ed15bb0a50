#include "engine/time/fixed_timestep.hpp"

#include <gtest/gtest.h>

namespace sks {
namespace {

TEST(FixedTimestep, RunsWholeTicksAndKeepsTheRemainder) {
  FixedTimestep step(60);
  EXPECT_EQ(step.advance(1.0 / 120.0), 0u);
  EXPECT_NEAR(step.interpolation(), 0.5, 1e-9);
  EXPECT_EQ(step.advance(1.0 / 120.0 + 1e-9), 1u);
  EXPECT_LT(step.interpolation(), 1e-6);
  EXPECT_EQ(step.advance(3.0 / 60.0 + 1e-9), 3u);
}

TEST(FixedTimestep, OneSecondIsSixtyTicksHoweverItIsSliced) {
  FixedTimestep coarse(60);
  FixedTimestep fine(60);
  std::uint32_t coarse_ticks = 0;
  std::uint32_t fine_ticks = 0;
  for (int i = 0; i < 10; ++i) coarse_ticks += coarse.advance(0.1);
  for (int i = 0; i < 1000; ++i) fine_ticks += fine.advance(0.001);
  EXPECT_NEAR(coarse_ticks, 60u, 1u);
  EXPECT_NEAR(fine_ticks, 60u, 1u);
}

TEST(FixedTimestep, CatchUpIsCappedAndTheExcessDropped) {
  FixedTimestep step(60, 8);
  EXPECT_EQ(step.advance(5.0), 8u) << "a 5 s stall runs 8 ticks, not 300";
  EXPECT_LT(step.interpolation(), 1.0);
  EXPECT_GT(step.dropped_seconds(), 4.5);
  EXPECT_EQ(step.advance(1.0 / 60.0 + 1e-9), 1u) << "then it is back to normal";
}

TEST(FixedTimestep, SpeedScalesTimeAndBadInputRunsNothing) {
  FixedTimestep step(60);
  EXPECT_EQ(step.advance(1.0 / 60.0 + 1e-9, 4.0), 4u);
  EXPECT_EQ(step.advance(-1.0), 0u);
  EXPECT_EQ(step.advance(0.5, 0.0), 0u);
}

}  // namespace
}  // namespace sks
