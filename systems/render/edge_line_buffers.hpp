#pragma once
// The GPU copies of the scene meshes' drawable edges (mesh_edges.hpp) as screen-space line quads:
// four vertices an edge, each with its own end, the other end, and the normals of the faces on
// either side, so the line shader can tell a silhouette and widen the quad in pixels. Built once
// per shared shape, in its own space, and drawn at each entity's transform; a deformed building
// gets lines of its own (world space), uploaded again when its DeformedMesh changes revision. The
// ground that runs on to the horizon (`skipped`) has none, its border being no edge of the site.

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "components/scene_mesh.hpp"
#include "engine/ecs/world.hpp"
#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"
#include "systems/render/mesh_edges.hpp"

namespace sks::render {

class EdgeLineBuffers {
 public:
  struct Lines {
    explicit Lines(const gl::Api& api) : array(api), vertices(api), indices(api) {}
    GLsizei index_count = 0;
    gfx::VertexArray array;
    gfx::Buffer vertices;
    gfx::Buffer indices;
  };

  // A shape's edges, shared by the entities that place it.
  struct ShapeLines {
    explicit ShapeLines(const gl::Api& api) : lines(api) {}
    std::shared_ptr<const MeshShape> source;  // kept alive, so that its address names it
    std::vector<MeshEdge> edges;              // topology, worked out once
    Lines lines;
  };

  // What one entity draws: its shape's lines at its transform, or lines of its own.
  struct Drawn {
    const Lines* lines = nullptr;
    glm::mat4 model{1.0f};
  };

  explicit EdgeLineBuffers(const gl::Api& api) : api_(api) {}

  // Brings the lines in line with the World's SceneMesh entities but `skipped`.
  void update(const ecs::World& world, ecs::Entity skipped);
  const std::vector<Drawn>& lines() const { return shown_; }
  // Line sets uploaded so far (each shape once, each deformed revision once), for tests.
  std::size_t upload_count() const { return upload_count_; }

 private:
  struct Entry {
    std::shared_ptr<const ShapeLines> shape;
    std::unique_ptr<Lines> own;  // a deformed building's
    std::uint32_t revision = 0;
  };

  std::shared_ptr<const ShapeLines> shape_lines(const SceneMesh& mesh);
  void upload(Lines& lines, const std::vector<MeshEdge>& edges, std::span<const glm::vec3> positions,
              const std::vector<std::uint32_t>& indices, bool dynamic);

  const gl::Api& api_;
  std::map<ecs::Entity, Entry> entries_;
  std::map<const MeshShape*, std::weak_ptr<const ShapeLines>> shapes_;
  std::vector<Drawn> shown_;
  std::vector<float> staging_;
  std::size_t upload_count_ = 0;
};

}  // namespace sks::render
