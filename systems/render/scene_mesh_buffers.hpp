#pragma once
// The GPU copies of the World's scene meshes: one vertex buffer (positions, normals and texture
// coordinates interleaved), index buffer and vertex array per SceneMesh entity, with its parts. A mesh is uploaded when it
// first appears; its vertices again only when its DeformedMesh comes, goes or changes revision.
// The rest geometry (SceneMesh) is taken as fixed for as long as its entity lives.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "components/scene_mesh.hpp"
#include "engine/ecs/world.hpp"
#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"

namespace sks::render {

class SceneMeshBuffers {
 public:
  struct Mesh {
    explicit Mesh(const gl::Api& api) : array(api), vertices(api), indices(api) {}
    ecs::Entity entity;
    std::vector<SurfacePart> parts;  // never empty: a SceneMesh without parts gets one white part
    glm::vec3 centre{0.0f};          // of the drawn (deformed or rest) geometry's bounds
    glm::vec3 half_size{0.0f};       // of those bounds
    bool deformed = false;
    std::uint32_t revision = 0;  // the DeformedMesh's, when `deformed`
    gfx::VertexArray array;
    gfx::Buffer vertices;
    gfx::Buffer indices;
  };

  explicit SceneMeshBuffers(const gl::Api& api) : api_(api) {}

  // Brings the buffers in line with the World's SceneMesh entities, in the pool's order. True when
  // anything drawn changed (a mesh came, went or moved): a shadow map rendered before is stale.
  bool update(const ecs::World& world);

  const std::vector<std::unique_ptr<Mesh>>& meshes() const { return meshes_; }

  struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()};
    glm::vec3 hi{std::numeric_limits<float>::lowest()};
    bool empty = true;
  };
  // Around what the last update() changed: meshes that came or went, and re-uploaded ones where
  // they were and where they are now. A shadow map that sees none of it stays as it was.
  const Box& changed_box() const { return changed_box_; }
  // Vertex uploads so far (a new mesh counts one), for tests of the re-upload rule.
  std::size_t upload_count() const { return upload_count_; }

 private:
  void upload_vertices(const ecs::World& world, const SceneMesh& scene_mesh, Mesh& mesh);
  std::unique_ptr<Mesh> make_mesh(const ecs::World& world, ecs::Entity entity, const SceneMesh& scene_mesh);

  const gl::Api& api_;
  std::vector<std::unique_ptr<Mesh>> meshes_;
  std::vector<float> staging_;  // reused between uploads
  std::size_t upload_count_ = 0;
  Box changed_box_;
};

}  // namespace sks::render
