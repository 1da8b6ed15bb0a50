#include "systems/render/light_frustum.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace sks::render {

namespace {

// The window's side is rounded up to 1/16 of the next power of two: bounds that grow a little
// keep the same texel size, and when it does change it is by at most about 1/16.
float quantized_side(float side) {
  const float step = std::exp2(std::ceil(std::log2(std::max(side, 1.0f)))) / 16.0f;
  return std::ceil(side / step) * step;
}

// PCF reads a texel beyond the one it hits; leave a margin so the site's edge never reads the border.
constexpr int margin_texels = 2;
// Depth slack beyond the bounds, metres, so caps of the box are not clipped by rounding.
constexpr float depth_margin = 1.0f;

// The box in the light's view space around a world box's eight corners.
std::pair<glm::vec3, glm::vec3> light_space_box(const glm::mat4& view, glm::vec3 lo, glm::vec3 hi) {
  glm::vec3 light_min(std::numeric_limits<float>::max());
  glm::vec3 light_max(std::numeric_limits<float>::lowest());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p{(corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z};
    const glm::vec3 q = glm::vec3(view * glm::vec4(p, 1.0f));
    light_min = glm::min(light_min, q);
    light_max = glm::max(light_max, q);
  }
  return {light_min, light_max};
}

}  // namespace

LightFrustum fit_light_frustum(glm::vec3 sun_direction, const SiteBounds& bounds, int map_size) {
  const float length = glm::length(sun_direction);
  const glm::vec3 d = length > 1e-6f ? sun_direction / length : glm::vec3(0.0f, -1.0f, 0.0f);
  const glm::vec3 up = std::abs(d.y) > 0.99f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  LightFrustum f;
  f.view = glm::lookAt(glm::vec3(0.0f), d, up);

  // The window across the light covers what casts: a shadow falls where its caster is, seen from
  // the sun. The depth range covers everything, receivers too, so none falls beyond the far plane.
  const glm::vec3 lo = bounds.empty ? glm::vec3(-0.5f) : bounds.min;
  const glm::vec3 hi = bounds.empty ? glm::vec3(0.5f) : bounds.max;
  const auto [light_min, light_max] = light_space_box(f.view, lo, hi);
  const auto [caster_min, caster_max] =
      bounds.empty || bounds.no_casters ? std::pair(light_min, light_max) : light_space_box(f.view, bounds.caster_min, bounds.caster_max);

  const float side = quantized_side(std::max(caster_max.x - caster_min.x, caster_max.y - caster_min.y));
  f.texel_size = side / static_cast<float>(map_size - 2 * margin_texels);
  const float half = 0.5f * f.texel_size * static_cast<float>(map_size);
  const float cx = std::round(0.5f * (caster_min.x + caster_max.x) / f.texel_size) * f.texel_size;
  const float cy = std::round(0.5f * (caster_min.y + caster_max.y) / f.texel_size) * f.texel_size;
  // View space looks down -z: the nearest point has the largest z.
  // In coarse steps too, so that a building deforming a little leaves the range, and with it the
  // near cascades, as they were.
  const float depth_step = quantized_side(light_max.z - light_min.z + 2.0f * depth_margin) / 16.0f;
  f.depth_near = std::floor((-light_max.z - depth_margin) / depth_step) * depth_step;
  f.depth_far = std::ceil((-light_min.z + depth_margin) / depth_step) * depth_step;
  f.projection = glm::ortho(cx - half, cx + half, cy - half, cy + half, f.depth_near, f.depth_far);
  f.view_projection = f.projection * f.view;
  return f;
}

Sphere bounding_sphere(const std::array<glm::vec3, 8>& corners) {
  Sphere s;
  for (const glm::vec3& c : corners) s.centre += c;
  s.centre /= 8.0f;
  for (const glm::vec3& c : corners) s.radius = std::max(s.radius, glm::length(c - s.centre));
  return s;
}

bool window_holds(const LightFrustum& frustum, const Sphere& sphere) {
  const glm::vec4 p = frustum.view_projection * glm::vec4(sphere.centre, 1.0f);
  // Orthographic: x and y scale alike, and w is 1.
  const float r = sphere.radius * frustum.projection[0][0];
  return std::abs(p.x) + r <= 1.0f && std::abs(p.y) + r <= 1.0f;
}

LightFrustum fit_cascade_frustum(const LightFrustum& site, const std::array<glm::vec3, 8>& corners, int map_size, float guard) {
  const Sphere sphere = bounding_sphere(corners);
  LightFrustum f = site;
  f.texel_size = quantized_side(2.0f * guard * sphere.radius) / static_cast<float>(map_size - 2 * margin_texels);
  const float half = 0.5f * f.texel_size * static_cast<float>(map_size);
  const glm::vec3 light_centre = glm::vec3(f.view * glm::vec4(sphere.centre, 1.0f));
  const float cx = std::round(light_centre.x / f.texel_size) * f.texel_size;
  const float cy = std::round(light_centre.y / f.texel_size) * f.texel_size;
  f.projection = glm::ortho(cx - half, cx + half, cy - half, cy + half, f.depth_near, f.depth_far);
  f.view_projection = f.projection * f.view;
  return f;
}

}  // namespace sks::render
