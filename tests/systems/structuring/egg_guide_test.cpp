#include "systems/structuring/egg_guide.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace sks::contour {
namespace {

constexpr double a = egg_half_length;
constexpr double b = egg_half_width;
constexpr double w = egg_asymmetry;

TEST(EggGuide, TheFrontIsOneAndTheRearHalf) {
  EXPECT_NEAR(egg_radius({1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(egg_radius({-1, 0}), 0.5, 1e-12) << "the paper: |b_i - b_(i+1)| divided by 2 at the rear";
  const double x = egg_ray_origin;
  const double side = b * std::sqrt((a * a - x * x) / (a * a + w * w + 2.0 * w * x));
  EXPECT_NEAR(egg_radius({0, 1}), side, 1e-12);
  EXPECT_NEAR(egg_radius({0, -1}), side, 1e-12);
  EXPECT_LT(side, 0.5) << "sideways the tip moves less than half as far as the tool";
}

TEST(EggGuide, EveryProjectedPointLiesOnTheHugelschafferEgg) {
  for (int i = 0; i < 64; ++i) {
    const double t = 2.0 * 3.14159265358979323846 * i / 64.0;
    const glm::dvec2 direction{std::cos(t), std::sin(t)};
    const glm::dvec2 p = glm::dvec2(egg_ray_origin, 0.0) + egg_radius(direction) * direction;
    const double residual = p.y * p.y * (a * a + w * w + 2.0 * w * p.x) - b * b * (a * a - p.x * p.x);
    EXPECT_NEAR(residual, 0.0, 1e-12) << "direction " << i;
    EXPECT_NEAR(egg_radius({direction.x, -direction.y}), egg_radius(direction), 1e-12) << "symmetric about d";
  }
}

TEST(EggGuide, TheFrontIsNarrowerThanTheRear) {
  // Width across the axis at equal distances ahead of and behind the egg's centre.
  const auto half_width_at = [](double x) { return b * std::sqrt((a * a - x * x) / (a * a + w * w + 2.0 * w * x)); };
  EXPECT_LT(half_width_at(0.5), half_width_at(-0.5));
}

TEST(EggGuide, TheTipFollowsAheadOneToOneAndBackAtHalf) {
  const glm::vec2 anchor{300, 200};
  const glm::vec2 d = glm::normalize(glm::vec2(3, -4));
  EXPECT_NEAR(glm::length(guided_tip(anchor, d, anchor + 50.0f * d) - (anchor + 50.0f * d)), 0.0f, 1e-3f);
  EXPECT_NEAR(glm::length(guided_tip(anchor, d, anchor - 50.0f * d) - (anchor - 25.0f * d)), 0.0f, 1e-3f);
  EXPECT_EQ(guided_tip(anchor, d, anchor), anchor);
}

TEST(EggGuide, GuidanceIsTheSameAtEveryScaleAndStaysOnTheToolsRay) {
  const glm::vec2 anchor{640, 360};
  const glm::vec2 d{0, -1};
  const glm::vec2 offset{30, -40};
  const glm::vec2 near = guided_tip(anchor, d, anchor + offset) - anchor;
  const glm::vec2 far = guided_tip(anchor, d, anchor + 10.0f * offset) - anchor;
  EXPECT_NEAR(glm::length(far - 10.0f * near), 0.0f, 1e-3f);
  EXPECT_NEAR(near.x * offset.y - near.y * offset.x, 0.0f, 1e-2f) << "a radial projection";
  EXPECT_LT(glm::length(near), glm::length(offset));
}

TEST(EggGuide, AToolStrayingAcrossDIsHeldNearTheHalfLine) {
  const glm::vec2 anchor{0, 0};
  const glm::vec2 d{1, 0};
  const glm::vec2 tip = guided_tip(anchor, d, {10, 30});
  EXPECT_LT(tip.y, 0.6f * 30.0f) << "the pen went 30 px sideways, the shape less than 18";
  EXPECT_GT(tip.y, 0.0f) << "but it still steers";
}

TEST(EggGuide, TheTipDependsOnWhereThePenIsNotOnHowOftenItReports) {
  // The same pen path sampled every pixel and every 7 pixels ends at the same tip: a guide that
  // acted on each motion would lag more at the higher rate.
  const glm::vec2 anchor{0, 0};
  const glm::vec2 d{1, 0};
  const auto path = [](int i) { return glm::vec2(static_cast<float>(i), 0.3f * static_cast<float>(i)); };
  glm::vec2 dense{0};
  glm::vec2 sparse{0};
  for (int i = 0; i <= 70; ++i) dense = guided_tip(anchor, d, path(i));
  for (int i = 0; i <= 70; i += 7) sparse = guided_tip(anchor, d, path(i));
  EXPECT_EQ(dense, sparse);
}

}  // namespace
}  // namespace sks::contour
