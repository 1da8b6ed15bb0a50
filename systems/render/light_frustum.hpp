#pragma once
// The sun's orthographic frustum for the shadow map: its window across the light fitted to what
// casts shadows, its depth to the whole site. Its window is
// a square whose side is rounded up to coarse steps and whose centre moves in whole texels, so a
// world point always lands on the same place within a texel: shadow edges do not crawl while a
// building deforms and the bounds change a little (and the camera never enters into it at all).

#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "systems/render/shown_geometry.hpp"

namespace sks::render {

struct LightFrustum {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::mat4 view_projection{1.0f};
  float texel_size = 1.0f;  // metres covered by one shadow-map texel
  float depth_near = 0.0f;  // the orthographic depth range, metres along the light from its view's origin
  float depth_far = 1.0f;

  bool operator==(const LightFrustum&) const = default;
};

// `sun_direction`: the way the light travels (need not be unit; a zero vector shines straight
// down). Empty bounds give a 1 m box at the origin.
LightFrustum fit_light_frustum(glm::vec3 sun_direction, const SiteBounds& bounds, int map_size);

// A shadow cascade for part of the view: the light's window a square around the bounding sphere
// of `corners` (the eight corners of that part), so that its size is the same however the camera
// turns or moves, and its centre moved in whole texels; the light and depth range are `site`'s,
// so everything between the sun and the part casts into it.
// `guard`: how much wider than the sphere the window is (1: just around it), so that the view
// can move a little before the cascade must be drawn again.
LightFrustum fit_cascade_frustum(const LightFrustum& site, const std::array<glm::vec3, 8>& corners, int map_size,
                                 float guard = 1.0f);

// The bounding sphere of a part of the view, as fit_cascade_frustum puts it around `corners`.
struct Sphere {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
  bool operator==(const Sphere&) const = default;
};
Sphere bounding_sphere(const std::array<glm::vec3, 8>& corners);
// Whether the light's window of `frustum` holds all of `sphere` (depth is not looked at).
bool window_holds(const LightFrustum& frustum, const Sphere& sphere);

}  // namespace sks::render
