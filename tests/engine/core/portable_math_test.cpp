#include "engine/core/portable_math.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sks {
namespace {

TEST(PortableMath, Atan2AgreesWithLibmToAFewUlps) {
  for (int i = -50; i <= 50; ++i)
    for (int j = -50; j <= 50; ++j) {
      const double y = i * 0.37, x = j * 0.53;
      EXPECT_NEAR(portable_atan2(y, x), std::atan2(y, x), 4e-16 * 4.0) << y << " " << x;
    }
  EXPECT_NEAR(portable_atan2(1e-300, 1.0), 1e-300, 1e-310);
  EXPECT_NEAR(portable_atan2(1.0, 1e-300), pi / 2.0, 1e-15);
}

TEST(PortableMath, Atan2QuadrantsAndZero) {
  EXPECT_EQ(portable_atan2(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(portable_atan2(0.0, -1.0), pi);
  EXPECT_DOUBLE_EQ(portable_atan2(-1.0, 0.0), -pi / 2.0);
  EXPECT_DOUBLE_EQ(portable_atan2(1.0, 1.0), pi / 4.0);
  EXPECT_DOUBLE_EQ(portable_atan2(-1.0, -1.0), -3.0 * pi / 4.0);
}

TEST(PortableMath, ExpAgreesWithLibmRelatively) {
  for (int i = -700; i <= 700; ++i) {
    const double x = i * 1.013;
    const double e = std::exp(x);
    EXPECT_NEAR(portable_exp(x) / e, 1.0, 4e-15) << x;
  }
  EXPECT_EQ(portable_exp(0.0), 1.0);
  EXPECT_EQ(portable_exp(-800.0), 0.0);
  EXPECT_TRUE(std::isinf(portable_exp(800.0)));
}

TEST(PortableMath, SinAndCosAgreeWithLibmToAFewUlps) {
  for (int i = -20000; i <= 20000; ++i) {
    const double x = i * 0.0137;
    EXPECT_NEAR(portable_sin(x), std::sin(x), 4e-16) << x;
    EXPECT_NEAR(portable_cos(x), std::cos(x), 4e-16) << x;
  }
  EXPECT_EQ(portable_sin(0.0), 0.0);
  EXPECT_EQ(portable_cos(0.0), 1.0);
  EXPECT_NEAR(portable_sin(1e-300), 1e-300, 1e-315);
  EXPECT_NEAR(portable_sin(pi / 2.0), 1.0, 1e-16);
  EXPECT_NEAR(portable_cos(pi), -1.0, 1e-16);
  EXPECT_NEAR(portable_sin(-pi / 6.0), -0.5, 2e-16);
  EXPECT_TRUE(std::isnan(portable_sin(INFINITY)));
}

}  // namespace
}  // namespace sks
