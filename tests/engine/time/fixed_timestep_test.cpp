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

TEST(FixedTimestep, FramesOfAQuarterSecondStillRunSixtyTicksASecond) {
  FixedTimestep step(60);
  std::uint32_t ticks = 0;
  for (int frame = 0; frame < 40; ++frame) {
    const std::uint32_t due = step.advance(0.25);
    EXPECT_GE(due, 14u) << "frame " << frame;
    ticks += due;
  }
  EXPECT_NEAR(ticks, 600u, 1u) << "10 s at 4 frames a second";
  EXPECT_EQ(step.dropped_seconds(), 0.0);
}

TEST(FixedTimestep, OnlyTimeBeyondTheLagBoundIsDropped) {
  FixedTimestep step(60, CatchUpLimits{1.0, 0.25});
  step.add(5.0);
  EXPECT_NEAR(step.ticks_due(), 60u, 1u) << "a 5 s stall keeps one second due, not 300 ticks";
  EXPECT_NEAR(step.dropped_seconds(), 4.0, 1.0 / 60.0 + 1e-9);
  std::uint32_t ran = 0;
  while (step.take_tick()) ++ran;
  EXPECT_NEAR(ran, 60u, 1u);
  EXPECT_EQ(step.advance(1.0 / 60.0), 1u) << "then it is back to normal";
}

TEST(FixedTimestep, TicksLeftDueCarryToTheNextFrame) {
  FixedTimestep step(60);
  step.add(0.5);
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(step.take_tick());
  EXPECT_EQ(step.ticks_due(), 20u) << "a frame that stopped its catch-up early leaves the rest due";
  EXPECT_DOUBLE_EQ(step.interpolation(), 1.0) << "the display draws the last tick while ticks are due";
  EXPECT_EQ(step.advance(0.0), 20u);
  EXPECT_EQ(step.dropped_seconds(), 0.0);
}

TEST(FixedTimestep, SpeedScalesTimeAndBadInputRunsNothing) {
  FixedTimestep step(60);
  EXPECT_EQ(step.advance(1.0 / 60.0 + 1e-9, 4.0), 4u);
  EXPECT_EQ(step.advance(-1.0), 0u);
  EXPECT_EQ(step.advance(0.5, 0.0), 0u);
}

TEST(FixedTimestep, SixteenTimesFasterRunsSixteenTicksAFrame) {
  FixedTimestep step(60);
  std::uint32_t ticks = 0;
  for (int frame = 0; frame < 60; ++frame) ticks += step.advance(1.0 / 60.0, 16.0);
  EXPECT_NEAR(ticks, 960u, 1u);
  EXPECT_EQ(step.dropped_seconds(), 0.0);
}

}  // namespace
}  // namespace sks
