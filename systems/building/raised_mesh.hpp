#pragma once
// A building made from a shape drawn in the studio (issue 20): a footprint drawn on the ground
// raised into walls and a flat roof, or a side profile revolved into a round tower. The drawing's
// canvas pixels become metres at `metres_per_pixel`: a top view (canvas x along world x, canvas y
// along world z, as seen from above) for a footprint, a side view (canvas y down is height down)
// for a profile. The mesh is centred on its footprint's centroid at ground level (y = 0), its
// walls cut into rings along the height so that bending, twisting and inflating stay smooth.
// Triangles are counter-clockwise from outside, as glTF's are, with per-vertex normals.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "components/contour.hpp"

namespace sks::building {

struct RaisedMesh {
  std::vector<glm::vec3> positions;  // metres
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;
  glm::dvec2 centre_pixels{0.0};     // the canvas point the local origin stands on
};

// Rings of wall between the ground and the roof: about one per 1/24 of the height, so a bend of
// 90 degrees turns each ring by less than 4.
inline constexpr int wall_rings = 24;

// A raised building's material until someone paints it: light concrete (linear RGBA).
inline constexpr glm::vec4 raised_building_colour{0.78f, 0.76f, 0.72f, 1.0f};

// Outer loops with the holes inside them; throws std::invalid_argument for a contour with no
// outer loop of three points, a height or scale not above zero.
RaisedMesh raise_footprint(const Contour& footprint, double metres_per_pixel, double height_metres);

// The outer loop's width at each height, revolved around a vertical axis through the loop's
// middle (its height is the loop's): `segments` around. Same refusals.
RaisedMesh revolve_profile(const Contour& profile, double metres_per_pixel, int segments = 48);

// The canvas point a raised footprint's mesh is centred on (RaisedMesh::centre_pixels): the
// centroid of its area, holes counting against it. Same refusal as raise_footprint.
glm::dvec2 footprint_centroid(const Contour& footprint);

// The area the footprint covers, square pixels: outer loops less their holes.
double footprint_area(const Contour& footprint);

}  // namespace sks::building
