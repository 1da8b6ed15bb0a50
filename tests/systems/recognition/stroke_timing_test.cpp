#include "systems/recognition/stroke_timing.hpp"

#include <gtest/gtest.h>

namespace sks::recognition {
namespace {

StrokePoints line_at(double hz, int samples) {
  StrokePoints points;
  for (int i = 0; i < samples; ++i) points.push_back({100.0 + 3.0 * i, 200.0, 1000.0 * i / hz});
  return points;
}

TEST(StrokeTiming, APensOwnTimesAreBelievedAtAnyRate) {
  EXPECT_TRUE(timing_is_trustworthy(line_at(60.0, 30)));
  EXPECT_TRUE(timing_is_trustworthy(line_at(240.0, 120)));
  EXPECT_TRUE(timing_is_trustworthy(line_at(2000.0, 400))) << "a 2 kHz pen";
}

TEST(StrokeTiming, SamplesStampedInBurstsWhenPolledAreNot) {
  StrokePoints points = line_at(60.0, 32);
  for (std::size_t i = 0; i < points.size(); ++i) points[i].t_ms = 133.3 * static_cast<double>(i / 8) + 0.1 * static_cast<double>(i % 8);
  EXPECT_FALSE(timing_is_trustworthy(points));
}

TEST(StrokeTiming, AFewSamplesAtTheSameTimeAmongManyAreForgiven) {
  StrokePoints points = line_at(120.0, 60);
  points[30].t_ms = points[29].t_ms + 0.05;  // one report the device sent twice as fast
  EXPECT_TRUE(timing_is_trustworthy(points));
}

TEST(StrokeTiming, APenRestingInPlaceIsNoBurst) {
  StrokePoints points = line_at(200.0, 20);
  for (int i = 0; i < 20; ++i) points.push_back({points.back().x, points.back().y, points.back().t_ms + 0.1});
  EXPECT_TRUE(timing_is_trustworthy(points)) << "only moving samples count";
}

TEST(StrokeTiming, NoDurationOrTooFewSamplesIsNothingToBelieve) {
  EXPECT_FALSE(timing_is_trustworthy({}));
  EXPECT_FALSE(timing_is_trustworthy(line_at(60.0, 2)));
  StrokePoints instant = line_at(60.0, 10);
  for (StrokePoint& p : instant) p.t_ms = 5.0;
  EXPECT_FALSE(timing_is_trustworthy(instant));
}

TEST(StrokeTiming, TimeGoingBackIsNotBelieved) {
  StrokePoints points = line_at(60.0, 10);
  points[5].t_ms = 1.0;
  EXPECT_FALSE(timing_is_trustworthy(points));
}

}  // namespace
}  // namespace sks::recognition
