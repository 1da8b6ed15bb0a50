#include "systems/render/shadow_cascades.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace sks::render {
namespace {

const glm::vec3 afternoon_sun = glm::normalize(glm::vec3(-0.36f, -0.8f, -0.48f));
constexpr int map_size = 2048;

// A site 100 times the demo's area: two kilometres a side.
const SiteBounds large_site{{-1000, 0, -1000}, {1000, 60, 1000}, false};

glm::mat4 street_view(glm::vec3 eye, glm::vec3 target) { return glm::lookAt(eye, target, glm::vec3(0, 1, 0)); }
const glm::mat4 lens = glm::perspective(0.9f, 16.0f / 9.0f, 0.5f, 5000.0f);

glm::vec3 ndc(const LightFrustum& f, glm::vec3 p) {
  const glm::vec4 q = f.view_projection * glm::vec4(p, 1.0f);
  return glm::vec3(q) / q.w;
}

TEST(ShadowCascades, NearCascadesAreFinerTheNearerTheyAre) {
  const ShadowCascades c =
      fit_shadow_cascades(afternoon_sun, large_site, street_view({0, 2, 0}, {100, 2, 30}), lens, map_size);
  EXPECT_EQ(c.layer[0], 0);
  EXPECT_EQ(c.layer[1], 1);
  EXPECT_EQ(c.layer[2], 2);
  EXPECT_LT(c.frusta[0].texel_size, c.frusta[1].texel_size);
  EXPECT_LT(c.frusta[1].texel_size, c.frusta[2].texel_size);
  EXPECT_LT(c.frusta[0].texel_size * 10.0f, c.frusta[2].texel_size) << "near shadows ten times crisper than the site's map";
  EXPECT_LT(c.split[0], c.split[1]);
  EXPECT_EQ(c.frusta[2], fit_light_frustum(afternoon_sun, large_site, map_size)) << "the last is the site's";
}

TEST(ShadowCascades, EachCoversItsPartOfTheView) {
  const glm::vec3 eye{0, 2, 0};
  const glm::vec3 forward = glm::normalize(glm::vec3(100, 0, 30));
  const ShadowCascades c = fit_shadow_cascades(afternoon_sun, large_site, street_view(eye, eye + forward), lens, map_size);
  // Points on the view axis just inside each part land inside that cascade's map.
  const float starts[2] = {1.0f, c.split[0] + 0.5f};
  const float ends[2] = {c.split[0] - 0.5f, c.split[1] - 0.5f};
  for (int k = 0; k < 2; ++k)
    for (const float d : {starts[k], ends[k]}) {
      const glm::vec3 q = ndc(c.frusta[static_cast<std::size_t>(k)], eye + forward * d);
      EXPECT_LT(std::abs(q.x), 1.0f) << "cascade " << k << " at " << d << " m";
      EXPECT_LT(std::abs(q.y), 1.0f) << "cascade " << k << " at " << d << " m";
    }
}

// The window keeps its size however the camera turns, and moves in whole texels as it walks, so
// shadow edges neither swim nor crawl during a walkthrough.
TEST(ShadowCascades, TurningKeepsTheSizeAndWalkingMovesInWholeTexels) {
  const ShadowCascades a = fit_shadow_cascades(afternoon_sun, large_site, street_view({0, 2, 0}, {100, 2, 30}), lens, map_size);
  const ShadowCascades turned = fit_shadow_cascades(afternoon_sun, large_site, street_view({0, 2, 0}, {-40, 5, 90}), lens, map_size);
  const ShadowCascades walked =
      fit_shadow_cascades(afternoon_sun, large_site, street_view({0.37f, 2, 0.21f}, {100.37f, 2, 30.21f}), lens, map_size);
  const glm::vec3 point{12.3f, 0.0f, 4.6f};
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.frusta[k].texel_size, turned.frusta[k].texel_size) << "cascade " << k;
    EXPECT_EQ(a.frusta[k].texel_size, walked.frusta[k].texel_size) << "cascade " << k;
    for (int axis = 0; axis < 2; ++axis) {
      const float texels_a = (ndc(a.frusta[k], point)[axis] * 0.5f + 0.5f) * map_size;
      const float texels_b = (ndc(walked.frusta[k], point)[axis] * 0.5f + 0.5f) * map_size;
      const float moved = texels_a - texels_b;
      EXPECT_NEAR(moved, std::round(moved), 0.02f) << "cascade " << k << " axis " << axis;
    }
  }
}

TEST(ShadowCascades, WhatWasDrawnIsKeptWhileItsWindowStillHoldsThePart) {
  const ShadowCascades first = fit_shadow_cascades(afternoon_sun, large_site, street_view({0, 2, 0}, {100, 2, 30}), lens, map_size);
  std::array<std::optional<LightFrustum>, shadow_cascade_count> drawn;
  for (std::size_t k = 0; k < drawn.size(); ++k) drawn[k] = first.frusta[k];
  const ShadowCascades step =
      fit_shadow_cascades(afternoon_sun, large_site, street_view({1.0f, 2, 0.5f}, {101, 2, 30.5f}), lens, map_size);
  EXPECT_NE(step.frusta[0], first.frusta[0]) << "fitted anew, the window would move";
  const ShadowCascades kept = cached_cascades(step, drawn);
  EXPECT_EQ(kept.frusta[0], first.frusta[0]);
  EXPECT_EQ(kept.frusta[1], first.frusta[1]);
  EXPECT_TRUE(window_holds(kept.frusta[0], step.part[0]));
  const ShadowCascades far_on =
      fit_shadow_cascades(afternoon_sun, large_site, street_view({60, 2, 40}, {160, 2, 70}), lens, map_size);
  EXPECT_EQ(cached_cascades(far_on, drawn).frusta[0], far_on.frusta[0]) << "out of the guard band: drawn again";
  drawn[0].reset();
  EXPECT_EQ(cached_cascades(step, drawn).frusta[0], step.frusta[0]) << "a layer holding nothing is drawn";
}

TEST(ShadowCascades, ACameraLookingAwayFromTheSiteReadsTheSitesMapOnly) {
  const SiteBounds small_site{{-50, 0, -50}, {50, 40, 50}, false};
  const ShadowCascades c =
      fit_shadow_cascades(afternoon_sun, small_site, street_view({0, 2, 400}, {0, 2, 800}), lens, map_size);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(c.layer[k], 2) << "cascade " << k;
}

TEST(ShadowCascades, AnOverviewOfASmallSiteNeedsNoFinerMapThanTheSites) {
  const SiteBounds small_site{{-50, 0, -50}, {50, 40, 50}, false};
  const glm::mat4 top = glm::ortho(-60.0f, 60.0f, -60.0f, 60.0f, 1.0f, 500.0f);
  const ShadowCascades c = fit_shadow_cascades(afternoon_sun, small_site,
                                               glm::lookAt(glm::vec3(0, 300, 0), glm::vec3(0), glm::vec3(0, 0, -1)), top, map_size);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(c.layer[k], 2) << "cascade " << k;
}

}  // namespace
}  // namespace sks::render
