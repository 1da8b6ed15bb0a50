#pragma once
// The edges a line drawing of a mesh can show, as SketchUp draws them: creases (where the faces
// on either side meet at more than 40 degrees), boundaries (an edge of one face only) and the
// edges where a smooth surface may turn from facing the eye to facing away (its silhouette,
// decided per frame by the line shader). Edges between faces in one plane never show and are
// left out. Vertices are welded by position, so flat-shaded meshes (a vertex per face corner)
// still share their edges. Topology is worked out once per mesh; face normals follow the shown
// positions.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace sks::render {

enum class EdgeKind : std::uint8_t { crease, boundary, smooth };

struct MeshEdge {
  std::uint32_t a = 0, b = 0;          // vertex indices (of the first vertex found at each end)
  std::uint32_t face_a = 0, face_b = 0;  // triangles on either side; face_b == face_a on a boundary
  EdgeKind kind = EdgeKind::smooth;
};

// The drawable edges of the triangles `indices` over `positions`, in a fixed order (by first
// appearance), so the same mesh always gives the same edges.
std::vector<MeshEdge> mesh_edges(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices);

// The unit normal of triangle `face` (counter-clockwise from its front).
glm::vec3 face_normal(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices, std::uint32_t face);

}  // namespace sks::render
