#include "systems/recognition/rubine_features.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/core/portable_math.hpp"

namespace sks::recognition {
namespace {

TEST(RubineFeatures, StraightStrokeToTheRight) {
  const StrokePoints s = {{0, 0, 0}, {10, 0, 10}, {20, 0, 20}, {30, 0, 30}};
  const FeatureVector f = rubine_features(s);
  const FeatureVector expected = {1, 0, 30, 0, 30, 1, 0, 30, 0, 0, 0, 1, 30};
  for (std::size_t i = 0; i < rubine_feature_count; ++i) EXPECT_DOUBLE_EQ(f[i], expected[i]) << "f" << i + 1;
}

// Right 20, then down 20 (y grows downwards): one quarter turn, signed as Rubine's formula gives it.
TEST(RubineFeatures, RightThenDown) {
  const StrokePoints s = {{0, 0, 0}, {10, 0, 10}, {20, 0, 20}, {20, 10, 30}, {20, 20, 50}};
  const FeatureVector f = rubine_features(s);
  const double diagonal = std::sqrt(800.0);
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  EXPECT_DOUBLE_EQ(f[1], 0.0);
  EXPECT_DOUBLE_EQ(f[2], diagonal);
  EXPECT_DOUBLE_EQ(f[3], pi / 4.0);
  EXPECT_DOUBLE_EQ(f[4], diagonal);
  EXPECT_DOUBLE_EQ(f[5], 20.0 / diagonal);
  EXPECT_DOUBLE_EQ(f[6], 20.0 / diagonal);
  EXPECT_DOUBLE_EQ(f[7], 40.0);
  EXPECT_DOUBLE_EQ(f[8], -pi / 2.0);
  EXPECT_DOUBLE_EQ(f[9], pi / 2.0);
  EXPECT_DOUBLE_EQ(f[10], pi * pi / 4.0);
  EXPECT_DOUBLE_EQ(f[11], 1.0);  // 10 px in 10 ms; the last step is 10 px in 20 ms
  EXPECT_DOUBLE_EQ(f[12], 50.0);
}

TEST(RubineFeatures, InitialDirectionFromTheThirdPointAfterFiltering) {
  // The jitter at the start lies within 3 px and is filtered, so the initial angle is straight down.
  const StrokePoints s = {{0, 0, 0}, {1, 0, 5}, {0, 1, 10}, {0, 10, 20}, {0, 20, 30}, {0, 30, 40}};
  const FeatureVector f = stroke_features(s);
  EXPECT_DOUBLE_EQ(f[0], 0.0);
  EXPECT_DOUBLE_EQ(f[1], 1.0);
  EXPECT_DOUBLE_EQ(f[7], 30.0);
  EXPECT_DOUBLE_EQ(f[9], 0.0);
}

TEST(RubineFeatures, DegenerateStrokesGiveFiniteFeatures) {
  for (const StrokePoints& s : {StrokePoints{}, StrokePoints{{5, 5, 0}}, StrokePoints{{5, 5, 0}, {5, 5, 0}}}) {
    const FeatureVector f = rubine_features(s);
    for (const double v : f) EXPECT_TRUE(std::isfinite(v));
  }
}

}  // namespace
}  // namespace sks::recognition
