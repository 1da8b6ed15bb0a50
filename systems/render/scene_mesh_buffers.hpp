#pragma once
// The GPU copies of the World's scene meshes. Each shared shape is uploaded once, however many
// entities place it: a vertex buffer (positions, normals and texture coordinates interleaved), an
// index buffer and a vertex array whose per-instance model matrix (attribute locations 3 to 6)
// comes from systems/render/instanced_draws.hpp at draw time. A deformed building gets a vertex
// buffer of its own (world space, drawn at the identity) over its shape's indices, uploaded again
// when its DeformedMesh comes, goes or changes revision. Shapes never change once shared.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "components/scene_mesh.hpp"
#include "engine/ecs/world.hpp"
#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"

namespace sks::render {

// Where the instanced model matrix is read: four vec4 columns from this location on.
inline constexpr GLuint model_attribute = 3;

class SceneMeshBuffers {
 public:
  // One vertex array ready to draw: a shape's, or a deformed building's own vertices.
  struct Geometry {
    explicit Geometry(const gl::Api& api) : array(api), vertices(api), indices(api) {}
    gfx::VertexArray array;
    gfx::Buffer vertices;
    gfx::Buffer indices;  // left empty by a deformed building's own: its array reads the shape's
  };

  // A shape as uploaded, shared by the Meshes that place it.
  struct Shape {
    explicit Shape(const gl::Api& api) : geometry(api) {}
    std::shared_ptr<const MeshShape> source;  // kept alive, so that its address names it
    Geometry geometry;
    std::vector<SurfacePart> parts;  // never empty: a shape without parts gets one white part
  };

  // One SceneMesh entity as drawn.
  struct Mesh {
    ecs::Entity entity;
    std::shared_ptr<const Shape> shape;
    std::unique_ptr<Geometry> own;  // a deformed building's vertices; null at rest
    glm::mat4 model{1.0f};          // the SceneMesh's transform; identity when `own` is drawn
    glm::vec3 centre{0.0f};         // of the drawn (deformed or rest) geometry's world bounds
    glm::vec3 half_size{0.0f};      // of those bounds
    std::uint32_t revision = 0;     // the DeformedMesh's, when deformed

    bool deformed() const { return own != nullptr; }
    const Geometry& drawn() const { return own != nullptr ? *own : shape->geometry; }
    const std::vector<SurfacePart>& parts() const { return shape->parts; }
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
  // Vertex uploads so far (each shape once, each deformed revision once), for tests of the upload rules.
  std::size_t upload_count() const { return upload_count_; }
  // Shapes uploaded and still drawn.
  std::size_t shape_count() const;

 private:
  std::shared_ptr<const Shape> shape_of(ecs::Entity entity, const SceneMesh& scene_mesh);
  std::unique_ptr<Mesh> make_mesh(const ecs::World& world, ecs::Entity entity, const SceneMesh& scene_mesh);
  void show(const ecs::World& world, const SceneMesh& scene_mesh, Mesh& mesh);
  void upload(const Geometry& geometry, std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
              const MeshShape& shape, bool dynamic);
  void describe_vertices(const Geometry& geometry, GLuint index_buffer);

  const gl::Api& api_;
  std::vector<std::unique_ptr<Mesh>> meshes_;
  std::map<const MeshShape*, std::weak_ptr<const Shape>> shapes_;
  std::vector<float> staging_;  // reused between uploads
  std::size_t upload_count_ = 0;
  Box changed_box_;
};

}  // namespace sks::render
