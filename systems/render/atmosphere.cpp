#include "systems/render/atmosphere.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "components/scene_mesh.hpp"
#include "systems/render/shown_geometry.hpp"

namespace sks::render {

namespace {

float smoothstep(float lo, float hi, float x) {
  const float t = std::clamp((x - lo) / (hi - lo), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

constexpr glm::vec3 day_zenith{0.20f, 0.38f, 0.80f};
constexpr glm::vec3 day_horizon{0.66f, 0.76f, 0.88f};
constexpr glm::vec3 night_zenith{0.010f, 0.014f, 0.035f};
constexpr glm::vec3 night_horizon{0.030f, 0.036f, 0.060f};
constexpr glm::vec3 low_sun{1.00f, 0.50f, 0.24f};

}  // namespace

FarGround far_ground(const ecs::World& world, const SiteBounds& bounds) {
  FarGround ground;
  if (bounds.empty) return ground;
  ground.height = bounds.min.y;
  const glm::vec2 across{bounds.max.x - bounds.min.x, bounds.max.z - bounds.min.z};
  ground.site_radius = std::max(0.5f * std::sqrt(across.x * across.x + across.y * across.y), 1.0f);
  const ecs::Pool<SceneMesh>* pool = world.find_pool<SceneMesh>();
  float widest = 0.0f;
  for (std::uint32_t pos = 0; pool != nullptr && pos < pool->size(); ++pos) {
    const SceneMesh& mesh = pool->read_at(pos);
    if (mesh.empty()) continue;
    const glm::vec3 lo = mesh.lo, hi = mesh.hi;
    const float area = (hi.x - lo.x) * (hi.z - lo.z);
    if (hi.y - lo.y >= flat_mesh_height || !(area > widest)) continue;
    widest = area;
    ground.height = hi.y;
    ground.colour = glm::vec3(mesh.geometry().first_material().base_color);
    ground.texture = mesh.geometry().first_material().base_color_texture;
    ground.mesh = pool->entities()[pos];
  }
  return ground;
}

SkyLook sky_look(glm::vec3 to_sun) {
  SkyLook look;
  // Civil twilight ends 6 degrees below the horizon; full day from about 15 degrees up.
  look.daylight = smoothstep(-0.10f, 0.26f, to_sun.y);
  look.zenith = glm::mix(night_zenith, day_zenith, look.daylight);
  look.horizon = glm::mix(night_horizon, day_horizon, look.daylight);
  const float low = smoothstep(-0.12f, 0.0f, to_sun.y) * (1.0f - smoothstep(0.05f, 0.35f, to_sun.y));
  look.sun_glow = glm::mix(glm::vec3(1.0f, 0.95f, 0.85f) * 0.35f * look.daylight, low_sun, low);
  return look;
}

}  // namespace sks::render
