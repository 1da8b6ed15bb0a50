#include "engine/hid/pressure_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sks::hid {
namespace {

TEST(HidPressureCurve, SoftnessZeroIsLinear) {
  for (int i = 0; i <= 100; ++i) EXPECT_NEAR(pressure_curve(i / 100.0, 0.0), i / 100.0, 1e-15);
}

TEST(HidPressureCurve, TheEndsAreFixedAndTheCurveRisesForEverySoftness) {
  for (const double s : {-1.0, -0.5, 0.0, 0.3, 1.0}) {
    EXPECT_EQ(pressure_curve(0.0, s), 0.0);
    EXPECT_EQ(pressure_curve(1.0, s), 1.0);
    EXPECT_EQ(pressure_curve(-0.5, s), 0.0);
    EXPECT_EQ(pressure_curve(1.5, s), 1.0);
    double last = 0.0;
    for (int i = 1; i <= 1000; ++i) {
      const double y = pressure_curve(i / 1000.0, s);
      EXPECT_GE(y, last) << "softness " << s << " at " << i;
      last = y;
    }
  }
}

TEST(HidPressureCurve, SofterGivesMoreForALightTouchAndTheExtremesAreKnown) {
  EXPECT_GT(pressure_curve(0.2, 0.5), 0.2);
  EXPECT_LT(pressure_curve(0.2, -0.5), 0.2);
  for (const double p : {0.01, 0.25, 0.5, 0.9}) {
    EXPECT_NEAR(pressure_curve(p, 1.0), 2.0 * std::sqrt(p) - p, 1e-12);
    EXPECT_NEAR(pressure_curve(p, -1.0), (1.0 - std::sqrt(1.0 - p)) * (1.0 - std::sqrt(1.0 - p)), 1e-12);
  }
  // Symmetric about the diagonal: s and -s are each other's inverse.
  const double y = pressure_curve(0.3, 0.4);
  EXPECT_NEAR(pressure_curve(y, -0.4), 0.3, 1e-12);
}

TEST(HidTipThreshold, PressesAtFivePercentAndReleasesBelowOne) {
  TipThreshold tip{PressureSettings{}};
  EXPECT_FALSE(tip.update(0.02));
  EXPECT_FALSE(tip.update(0.049));
  EXPECT_TRUE(tip.update(0.05));
  EXPECT_TRUE(tip.update(0.02)) << "between the thresholds the tip stays down";
  EXPECT_TRUE(tip.update(0.01));
  EXPECT_FALSE(tip.update(0.009));
  EXPECT_FALSE(tip.update(0.03)) << "and up again until the press threshold";
  tip.update(0.5);
  tip.reset();
  EXPECT_FALSE(tip.down());
}

TEST(HidTipThreshold, StrokePressureStartsAtTheReleaseThreshold) {
  const TipThreshold tip{PressureSettings{}};
  EXPECT_EQ(tip.stroke_pressure(0.01), 0.0);
  EXPECT_EQ(tip.stroke_pressure(0.0), 0.0);
  EXPECT_NEAR(tip.stroke_pressure(0.05), 0.04 / 0.99, 1e-15);
  EXPECT_EQ(tip.stroke_pressure(1.0), 1.0);
  const TipThreshold soft{PressureSettings{0.5, 0.05, 0.01}};
  EXPECT_NEAR(soft.stroke_pressure(0.5), pressure_curve(0.49 / 0.99, 0.5), 1e-15);
}

TEST(HidPressureSettings, OutOfRangeIsRefused) {
  EXPECT_NO_THROW(check_pressure_settings({}));
  EXPECT_THROW(check_pressure_settings({1.5, 0.05, 0.01}), std::runtime_error);
  EXPECT_THROW(check_pressure_settings({0.0, 0.01, 0.05}), std::runtime_error);
  EXPECT_THROW(check_pressure_settings({0.0, 1.0, 0.01}), std::runtime_error);
  EXPECT_THROW(check_pressure_settings({std::nan(""), 0.05, 0.01}), std::runtime_error);
}

}  // namespace
}  // namespace sks::hid
