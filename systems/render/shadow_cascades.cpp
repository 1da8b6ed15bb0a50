#include "systems/render/shadow_cascades.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace sks::render {

namespace {

// Between 0 (even steps) and 1 (logarithmic): the practical split scheme's usual weight.
constexpr float logarithmic_weight = 0.9f;
// Nothing is shadowed nearer the eye than this, metres; it keeps the logarithmic steps sane.
constexpr float nearest_shadow = 0.5f;
// A near cascade is kept only when its texels are at most this share of the site's.
constexpr float finer_enough = 0.75f;

// The four rays through the picture's corners in view space: where each meets the near plane and
// where it meets the depth half-way in the projection's depth range (finite even when the far
// plane is at infinity), and how deep the far plane is (infinity for such a projection).
struct CornerRays {
  std::array<glm::vec3, 4> near_end;
  std::array<glm::vec3, 4> mid_point;
  float far_depth = std::numeric_limits<float>::infinity();
};

CornerRays corner_rays(const glm::mat4& projection) {
  const glm::mat4 inverse = glm::inverse(projection);
  CornerRays rays;
  for (int i = 0; i < 4; ++i) {
    const float x = (i & 1) ? 1.0f : -1.0f, y = (i & 2) ? 1.0f : -1.0f;
    const glm::vec4 n = inverse * glm::vec4(x, y, -1.0f, 1.0f);
    const glm::vec4 m = inverse * glm::vec4(x, y, 0.0f, 1.0f);
    rays.near_end[static_cast<std::size_t>(i)] = glm::vec3(n) / n.w;
    rays.mid_point[static_cast<std::size_t>(i)] = glm::vec3(m) / m.w;
  }
  const glm::vec4 f = inverse * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
  if (std::abs(f.w) > 1e-12f && -f.z / f.w > 0.0f) rays.far_depth = -f.z / f.w;
  return rays;
}

// The world corners of the view between depths a and b (metres in front of the eye). View depth
// runs linearly along each corner ray, perspective or orthographic.
std::array<glm::vec3, 8> slice_corners(const CornerRays& rays, const glm::mat4& world_from_view, float a, float b) {
  std::array<glm::vec3, 8> corners;
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 n = rays.near_end[static_cast<std::size_t>(i)], m = rays.mid_point[static_cast<std::size_t>(i)];
    const float n_depth = -n.z, span = -m.z - n_depth;
    for (int end = 0; end < 2; ++end) {
      const float t = span > 0.0f ? ((end == 0 ? a : b) - n_depth) / span : 0.0f;
      corners[static_cast<std::size_t>(2 * i + end)] = glm::vec3(world_from_view * glm::vec4(n + (m - n) * t, 1.0f));
    }
  }
  return corners;
}

// How near the site comes to the eye: the nearest point of its box (0 inside it). This and
// site_reach are distances from the eye, whichever way the camera is turned, so the parts' sizes
// stay the same as it turns and the shadows do not swim.
float site_distance(const SiteBounds& bounds, glm::vec3 eye) {
  if (bounds.empty) return 0.0f;
  return glm::length(glm::max(glm::max(bounds.min - eye, eye - bounds.max), glm::vec3(0.0f)));
}

// How far the site reaches from the eye: its farthest corner.
float site_reach(const SiteBounds& bounds, glm::vec3 eye) {
  if (bounds.empty) return 0.0f;
  float farthest = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p{(corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                      (corner & 4) ? bounds.max.z : bounds.min.z};
    farthest = std::max(farthest, glm::length(p - eye));
  }
  return farthest;
}

}  // namespace

ShadowCascades fit_shadow_cascades(glm::vec3 sun_direction, const SiteBounds& bounds, const glm::mat4& camera_view,
                                   const glm::mat4& camera_projection, int map_size) {
  ShadowCascades cascades;
  const LightFrustum site = fit_light_frustum(sun_direction, bounds, map_size);
  cascades.frusta.fill(site);
  cascades.layer.fill(shadow_cascade_count - 1);
  const CornerRays rays = corner_rays(camera_projection);
  const glm::mat4 world_from_view = glm::inverse(camera_view);
  const glm::vec3 eye(world_from_view[3]);
  const float near = std::max({-rays.near_end[0].z, nearest_shadow, site_distance(bounds, eye)});
  const float far = std::min(rays.far_depth, site_reach(bounds, eye));
  if (!(far > near)) return cascades;  // nothing is there
  float start = near;
  for (int k = 0; k + 1 < shadow_cascade_count; ++k) {
    const float share = static_cast<float>(k + 1) / static_cast<float>(shadow_cascade_count);
    const float end = logarithmic_weight * near * std::pow(far / near, share) + (1.0f - logarithmic_weight) * (near + (far - near) * share);
    const auto ki = static_cast<std::size_t>(k);
    cascades.split[ki] = end;
    const std::array<glm::vec3, 8> corners = slice_corners(rays, world_from_view, start, end);
    cascades.part[ki] = bounding_sphere(corners);
    const LightFrustum cascade = fit_cascade_frustum(site, corners, map_size, cascade_guard);
    if (cascade.texel_size <= finer_enough * site.texel_size) {
      cascades.frusta[ki] = cascade;
      cascades.layer[ki] = k;
    }
    start = end;
  }
  return cascades;
}

ShadowCascades cached_cascades(const ShadowCascades& fitted, const std::array<std::optional<LightFrustum>, shadow_cascade_count>& drawn) {
  ShadowCascades cascades = fitted;
  for (std::size_t k = 0; k + 1 < cascades.frusta.size(); ++k) {
    if (cascades.layer[k] != static_cast<int>(k) || !drawn[k]) continue;
    const LightFrustum& held = *drawn[k];
    const LightFrustum& wanted = fitted.frusta[k];
    if (held.view == wanted.view && held.texel_size == wanted.texel_size && held.depth_near == wanted.depth_near &&
        held.depth_far == wanted.depth_far && window_holds(held, fitted.part[k]))
      cascades.frusta[k] = held;
  }
  return cascades;
}

}  // namespace sks::render
