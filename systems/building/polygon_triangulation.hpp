#pragma once
// Triangles covering a polygon with holes, for a footprint's roof and floor: each hole is bridged
// into the outer boundary by a segment that crosses nothing, then ears are clipped (a convex
// corner whose triangle holds no other vertex) until one triangle is left. The contour's dense
// samples make many corners nearly straight; those are clipped like any other, so the triangles
// cover the polygon exactly once and their areas add up to its area.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace sks::building {

// `outer` counter-clockwise (positive signed area with y up, or the contour's orientation: any
// consistent one), `holes` the other way. Returns indices into outer followed by each hole in turn,
// three per triangle, wound as `outer` is; empty for fewer than three points.
std::vector<std::uint32_t> triangulate(const std::vector<glm::dvec2>& outer, const std::vector<std::vector<glm::dvec2>>& holes);

double signed_area(const std::vector<glm::dvec2>& loop);

}  // namespace sks::building
