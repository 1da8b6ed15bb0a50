#pragma once
// Per-vertex normals of a triangle mesh: the area-weighted mean of the normals of the triangles
// that share the vertex. Vertices an author split at a hard edge (a box's corner) keep their
// faces' normals, vertices shared across a smooth surface (a round tower) get a smooth one, as
// glTF's NORMAL attribute would say. Counter-clockwise triangles face their normal.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace sks {

// A vertex in no triangle, or only in triangles of no area, gets +y. Indices must be below the
// vertex count (the glTF loader checks it).
std::vector<glm::vec3> vertex_normals(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices);

}  // namespace sks
