#include "systems/render/light_frustum.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace sks::render {
namespace {

const glm::vec3 afternoon_sun = glm::normalize(glm::vec3(-0.36f, -0.8f, -0.48f));

SiteBounds box(glm::vec3 lo, glm::vec3 hi) { return {lo, hi, false}; }

glm::vec3 ndc(const LightFrustum& f, glm::vec3 p) {
  const glm::vec4 q = f.view_projection * glm::vec4(p, 1.0f);
  return glm::vec3(q) / q.w;
}

TEST(LightFrustum, HoldsEveryCornerOfTheSite) {
  for (const glm::vec3 sun : {afternoon_sun, glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(0.9f, -0.1f, 0.0f), glm::vec3(0.0f)}) {
    const SiteBounds site = box({-110, 0, -90}, {120, 65, 100});
    const LightFrustum f = fit_light_frustum(sun, site, 2048);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p{(corner & 1) ? site.max.x : site.min.x, (corner & 2) ? site.max.y : site.min.y,
                        (corner & 4) ? site.max.z : site.min.z};
      const glm::vec3 q = ndc(f, p);
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GT(q[axis], -1.0f) << "corner " << corner << " axis " << axis;
        EXPECT_LT(q[axis], 1.0f) << "corner " << corner << " axis " << axis;
      }
    }
  }
}

TEST(LightFrustum, IsFittedTightlyAndNearerIsShallower) {
  const SiteBounds site = box({-100, 0, -100}, {100, 50, 100});
  const LightFrustum f = fit_light_frustum(afternoon_sun, site, 2048);
  // The window is at most about 1/16 wider than the site seen from the sun (under 300 m here).
  EXPECT_LT(f.texel_size * 2048.0f, 1.2f * 300.0f);
  // A point further along the light's travel is deeper in the map.
  EXPECT_LT(ndc(f, {0, 40, 0}).z, ndc(f, glm::vec3(0, 40, 0) + 20.0f * afternoon_sun).z);
}

// A world point keeps its place within a texel when the bounds change a little (a building
// stretching): the window moves by whole texels, so shadow edges do not crawl.
TEST(LightFrustum, MovesInWholeTexelsWhenTheBoundsChangeALittle) {
  const LightFrustum a = fit_light_frustum(afternoon_sun, box({-100, 0, -100}, {100, 50, 100}), 2048);
  const LightFrustum b = fit_light_frustum(afternoon_sun, box({-100, 0, -100}, {100.7f, 53.3f, 100}), 2048);
  ASSERT_EQ(a.texel_size, b.texel_size);
  EXPECT_NE(a.projection, b.projection) << "the test should move the window";
  for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(37.3f, 12.0f, -55.1f), glm::vec3(-80, 3, 91)}) {
    const glm::vec2 ta = (glm::vec2(ndc(a, p)) * 0.5f + 0.5f) * 2048.0f;
    const glm::vec2 tb = (glm::vec2(ndc(b, p)) * 0.5f + 0.5f) * 2048.0f;
    for (int axis = 0; axis < 2; ++axis) {
      const float shift = ta[axis] - tb[axis];
      EXPECT_NEAR(shift, std::round(shift), 2e-3f) << "axis " << axis;
    }
  }
}

// Flat ground far beyond the buildings casts nothing: the window shrinks to the buildings, and the
// ground still lies within the depth range, so the shadows on it are read.
TEST(LightFrustum, TheWindowCoversTheCastersAndTheDepthEverything) {
  SiteBounds site = box({-300, 0, -300}, {300, 60, 300});
  const LightFrustum whole = fit_light_frustum(afternoon_sun, site, 2048);
  site.caster_min = {-50, 0, -50};
  site.caster_max = {50, 60, 50};
  site.no_casters = false;
  const LightFrustum fitted = fit_light_frustum(afternoon_sun, site, 2048);
  EXPECT_LT(fitted.texel_size, 0.4f * whole.texel_size);
  for (const glm::vec3 ground : {glm::vec3(-300, 0, -300), glm::vec3(300, 0, 300), glm::vec3(300, 0, -300)}) {
    const float depth = ndc(fitted, ground).z;
    EXPECT_GT(depth, -1.0f);
    EXPECT_LT(depth, 1.0f);
  }
  // The shadow of the top of a caster falls on the ground where the sun's ray through it lands.
  const glm::vec3 top{50, 60, 50};
  const glm::vec3 shadow = top + afternoon_sun * (60.0f / -afternoon_sun.y);
  EXPECT_NEAR(ndc(fitted, shadow).x, ndc(fitted, top).x, 1e-4f);
  EXPECT_LT(std::abs(ndc(fitted, shadow).x), 1.0f);
}

TEST(LightFrustum, TheSameInputsGiveTheSameFrustum) {
  const SiteBounds site = box({-10, 0, -10}, {10, 30, 10});
  EXPECT_EQ(fit_light_frustum(afternoon_sun, site, 1024), fit_light_frustum(afternoon_sun, site, 1024));
  EXPECT_FALSE(fit_light_frustum(afternoon_sun, site, 1024) == fit_light_frustum(-afternoon_sun, site, 1024));
}

TEST(LightFrustum, AnEmptySiteGivesAUsableFrustum) {
  const LightFrustum f = fit_light_frustum(afternoon_sun, SiteBounds{}, 512);
  EXPECT_GT(f.texel_size, 0.0f);
  EXPECT_TRUE(std::isfinite(f.view_projection[3][3]));
}

}  // namespace
}  // namespace sks::render
