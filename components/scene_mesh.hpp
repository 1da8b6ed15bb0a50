#pragma once
// The rest geometry of a building or a piece of scenery: a shared MeshShape placed in the world
// (metres, y up) by its node's transform. Nodes that use one mesh share one shape, so memory and
// uploads grow with the file's distinct geometry, not with its node count. The transform keeps
// triangles counter-clockwise from the front: a mirroring node's shape has its winding flipped
// when it is read (engine/gltf/gltf_scene.hpp).

#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "components/component_ids.hpp"
#include "components/mesh_shape.hpp"

namespace sks {

// The shape of no vertices, shared by every SceneMesh not placed yet.
inline const std::shared_ptr<const MeshShape>& no_shape() {
  static const std::shared_ptr<const MeshShape> empty = std::make_shared<const MeshShape>();
  return empty;
}

struct SceneMesh {
  static constexpr std::uint16_t component_id = component_ids::scene_mesh;
  static constexpr const char* component_name = "SceneMesh";

  std::shared_ptr<const MeshShape> shape = no_shape();  // never null
  glm::mat4 transform{1.0f};                            // shape space to world space
  glm::vec3 lo{std::numeric_limits<float>::max()};      // the world-space box around the placed
  glm::vec3 hi{std::numeric_limits<float>::lowest()};   // vertices (lo > hi: none)
  std::uint64_t shape_hash = 0;                         // shape_hash(*shape), hashed for the shape's fields

  const MeshShape& geometry() const { return *shape; }
  std::size_t triangle_count() const { return shape->triangle_count(); }
  bool empty() const { return shape->positions.empty(); }
  glm::vec3 world_position(std::size_t vertex) const { return glm::vec3(transform * glm::vec4(shape->positions[vertex], 1.0f)); }

  static constexpr auto fields() {
    return std::make_tuple(&SceneMesh::shape_hash, &SceneMesh::transform, &SceneMesh::lo, &SceneMesh::hi);
  }
};

// A shape ready to be placed many times: its hash and its own box worked out once.
struct SharedShape {
  explicit SharedShape(std::shared_ptr<const MeshShape> shared) : shape(std::move(shared)) {
    if (shape == nullptr) throw std::logic_error("SharedShape: no shape");
    hash = shape_hash(*shape);
    for (const glm::vec3& p : shape->positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  std::shared_ptr<const MeshShape> shape;
  std::uint64_t hash = 0;
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{std::numeric_limits<float>::lowest()};
};

// `shared` at `transform`, with its world box worked out.
inline SceneMesh place_shape(const SharedShape& shared, const glm::mat4& transform) {
  SceneMesh mesh;
  mesh.shape = shared.shape;
  mesh.transform = transform;
  mesh.shape_hash = shared.hash;
  const std::size_t count = mesh.shape->positions.size();
  const bool turns = transform[0][1] != 0.0f || transform[0][2] != 0.0f || transform[1][0] != 0.0f || transform[1][2] != 0.0f ||
                     transform[2][0] != 0.0f || transform[2][1] != 0.0f;
  if (turns) {
    for (std::size_t i = 0; i < count; ++i) {
      mesh.lo = glm::min(mesh.lo, mesh.world_position(i));
      mesh.hi = glm::max(mesh.hi, mesh.world_position(i));
    }
    return mesh;
  }
  // Scaled and moved but not turned, each axis maps on its own: the shape's box corners bound the
  // placed vertices as tightly as the vertices themselves do.
  if (count == 0) return mesh;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner(c & 1 ? shared.hi.x : shared.lo.x, c & 2 ? shared.hi.y : shared.lo.y, c & 4 ? shared.hi.z : shared.lo.z);
    const glm::vec3 placed(transform * glm::vec4(corner, 1.0f));
    mesh.lo = glm::min(mesh.lo, placed);
    mesh.hi = glm::max(mesh.hi, placed);
  }
  return mesh;
}

inline SceneMesh place_shape(std::shared_ptr<const MeshShape> shape, const glm::mat4& transform = glm::mat4(1.0f)) {
  return place_shape(SharedShape(std::move(shape)), transform);
}

// A shape of its own, at `transform`.
inline SceneMesh place_shape(MeshShape shape, const glm::mat4& transform = glm::mat4(1.0f)) {
  return place_shape(std::make_shared<const MeshShape>(std::move(shape)), transform);
}

// What turns the shape's normals into the world's: the cofactor matrix of the transform's linear
// part (its determinant times the inverse transpose), which keeps normals at right angles to
// their surface under any scale and, with the winding flipped for a mirroring transform, facing
// out. Normalise after use.
inline glm::mat3 normal_transform(const glm::mat4& transform) {
  const glm::vec3 x(transform[0]), y(transform[1]), z(transform[2]);
  return glm::mat3(glm::cross(y, z), glm::cross(z, x), glm::cross(x, y));
}

// The placed vertices in world space, for the few systems that need them all at once.
inline std::vector<glm::vec3> world_positions(const SceneMesh& mesh) {
  std::vector<glm::vec3> out(mesh.shape->positions.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = mesh.world_position(i);
  return out;
}

inline std::vector<glm::vec3> world_normals(const SceneMesh& mesh) {
  const glm::mat3 n = normal_transform(mesh.transform);
  std::vector<glm::vec3> out(mesh.shape->normals.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const glm::vec3 w = n * mesh.shape->normals[i];
    const float length = glm::length(w);
    out[i] = length > 0.0f ? w / length : w;
  }
  return out;
}

}  // namespace sks
