#pragma once
// The sky over a site and the ground that runs on to the horizon under it: a sky that follows
// the sun (blue by day, warm at its rising and setting, dark at night), the site's ground
// extended as an endless plane, and a haze that thickens with distance on both, so no edge of
// the site's ground and no empty background shows from any viewpoint, a top view included.

#include <glm/vec3.hpp>

#include "components/scene_mesh.hpp"
#include "engine/ecs/world.hpp"
#include "systems/render/shown_geometry.hpp"

namespace sks::render {

// The plane the site stands on: its widest flat mesh (ground, lawn), or under everything.
struct FarGround {
  float height = 0.0f;           // world y of the plane
  glm::vec3 colour{0.30f, 0.42f, 0.22f};  // linear base colour, the widest flat mesh's
  SurfaceTexture texture;        // and its base colour texture, whose mean colour tints `colour`
  ecs::Entity mesh;              // that mesh's entity; none when the site has no flat mesh
  float site_radius = 100.0f;    // half the site's diagonal across xz, metres
};

// `bounds` are the world's site_bounds (systems/render/shown_geometry.hpp), worked out once.
FarGround far_ground(const ecs::World& world, const SiteBounds& bounds);

// What the sky and the haze look like for a sun at `to_sun` (unit, towards the sun).
struct SkyLook {
  glm::vec3 zenith{0.0f};
  glm::vec3 horizon{0.0f};   // also the haze's colour
  glm::vec3 sun_glow{0.0f};  // added around the sun, warm when it is low
  float daylight = 1.0f;     // 1 by day, 0 at night: scales the sky's light on the site
};

SkyLook sky_look(glm::vec3 to_sun);

// Distance at which the haze has covered 63% of what is behind it (1 - 1/e).
inline float haze_distance(const FarGround& ground) { return ground.site_radius * 25.0f > 400.0f ? ground.site_radius * 25.0f : 400.0f; }

}  // namespace sks::render
