#pragma once
// Cascaded shadow maps: the view cut by distance into parts, each with a shadow map of its own,
// so that shadows near the camera are as crisp on a site a thousand times the demo's as on the
// demo. The two nearest parts get cascades fitted to them (the cut follows the practical split
// scheme: between even and logarithmic steps); the last cascade is the whole site's frustum,
// which does not follow the camera, so a still site keeps it however the camera moves. A near
// cascade that would be no finer than the site's reads the site's instead.

#include <array>
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "systems/render/light_frustum.hpp"
#include "systems/render/shown_geometry.hpp"

namespace sks::render {

inline constexpr int shadow_cascade_count = 3;

struct ShadowCascades {
  std::array<LightFrustum, shadow_cascade_count> frusta;  // nearest first; the last is the site's
  std::array<int, shadow_cascade_count> layer{0, 1, 2};    // the map layer each cascade reads
  std::array<float, shadow_cascade_count - 1> split{};     // view depth, metres, where each near part ends
  std::array<Sphere, shadow_cascade_count - 1> part{};     // the near parts' bounding spheres

  bool operator==(const ShadowCascades&) const = default;
};

// How much wider than its part a near cascade's window is: the camera can move that far before
// the cascade must be drawn again (cached_cascades keeps the one drawn until then).
inline constexpr float cascade_guard = 1.3f;

// `camera_view` and `camera_projection`: the frame's camera (perspective or orthographic).
ShadowCascades fit_shadow_cascades(glm::vec3 sun_direction, const SiteBounds& bounds, const glm::mat4& camera_view,
                                   const glm::mat4& camera_projection, int map_size);

// `fitted` with each near cascade replaced by the one in `drawn` (what its map layer holds) where
// that one has the same light and texel size and its window still holds the part: the map need
// not be drawn again until the camera has moved out of the guard band.
ShadowCascades cached_cascades(const ShadowCascades& fitted, const std::array<std::optional<LightFrustum>, shadow_cascade_count>& drawn);

}  // namespace sks::render
