#include "engine/input/quantize.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace sks::input {
namespace {

TEST(Quantize, PositionsKeepASub256thOfAPixelAndRoundTripExactly) {
  EXPECT_EQ(quantize_position(640.0), 640 * 256);
  EXPECT_EQ(quantize_position(0.5 / 256.0 + 1e-12), 1);
  EXPECT_EQ(quantize_position(-3.25), -832);
  for (std::int32_t q : {0, 1, -1, 163840, 327679, -99999}) EXPECT_EQ(quantize_position(position_pixels(q)), q);
}

TEST(Quantize, PressureAndTiltAreClampedToTheirRanges) {
  EXPECT_EQ(quantize_pressure(1.0), 65535);
  EXPECT_EQ(quantize_pressure(2.0), 65535);
  EXPECT_EQ(quantize_pressure(-1.0), 0);
  EXPECT_EQ(quantize_pressure(0.8), 52428);
  EXPECT_FLOAT_EQ(pressure_unit(65535), 1.0f);
  EXPECT_EQ(quantize_tilt(10.0), 1000);
  EXPECT_EQ(quantize_tilt(-120.0), -9000);
  EXPECT_FLOAT_EQ(tilt_degrees(-500), -5.0f);
}

TEST(Quantize, BrokenDeviceValuesNeverOverflow) {
  EXPECT_EQ(quantize_position(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(quantize_position(1e300), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(quantize_position(-1e300), std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(quantize_pressure(std::numeric_limits<double>::quiet_NaN()), 0);
}

}  // namespace
}  // namespace sks::input
