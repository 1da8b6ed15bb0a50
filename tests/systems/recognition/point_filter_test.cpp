#include "systems/recognition/point_filter.hpp"

#include <gtest/gtest.h>

namespace sks::recognition {
namespace {

TEST(PointFilter, DropsPointsWithinThreePixelsOfTheLastKeptOne) {
  const StrokePoints in = {{0, 0, 0}, {1, 1, 5}, {2, 2, 10}, {3, 0, 15}, {3, 2.9, 20}, {10, 10, 25}};
  const StrokePoints out = filter_close_points(in);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].x, 0.0);
  EXPECT_EQ(out[1].x, 3.0);  // exactly 3 pixels away: kept
  EXPECT_EQ(out[1].t_ms, 15.0);
  EXPECT_EQ(out[2].x, 10.0);
}

TEST(PointFilter, KeepsEverythingAtDistanceZeroAndNothingOfAnEmptyStroke) {
  const StrokePoints in = {{0, 0, 0}, {0.5, 0, 1}, {1, 0, 2}};
  EXPECT_EQ(filter_close_points(in, 0.0).size(), 3u);
  EXPECT_TRUE(filter_close_points({}).empty());
}

}  // namespace
}  // namespace sks::recognition
