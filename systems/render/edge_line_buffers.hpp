#pragma once
// The GPU copies of the scene meshes' drawable edges (mesh_edges.hpp) as screen-space line quads:
// four vertices an edge, each with its own end, the other end, and the normals of the faces on
// either side, so the line shader can tell a silhouette and widen the quad in pixels. Built per
// SceneMesh entity on first use, uploaded again when its DeformedMesh changes revision; the
// ground that runs on to the horizon (`skipped`) has none, its border being no edge of the site.

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "engine/ecs/world.hpp"
#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"
#include "systems/render/mesh_edges.hpp"

namespace sks::render {

class EdgeLineBuffers {
 public:
  struct Lines {
    explicit Lines(const gl::Api& api) : array(api), vertices(api), indices(api) {}
    std::vector<MeshEdge> edges;  // topology, worked out once
    bool deformed = false;
    std::uint32_t revision = 0;
    GLsizei index_count = 0;
    gfx::VertexArray array;
    gfx::Buffer vertices;
    gfx::Buffer indices;
  };

  explicit EdgeLineBuffers(const gl::Api& api) : api_(api) {}

  // Brings the lines in line with the World's SceneMesh entities but `skipped`.
  void update(const ecs::World& world, ecs::Entity skipped);
  const std::vector<const Lines*>& lines() const { return shown_; }

 private:
  void upload(const ecs::World& world, ecs::Entity entity, Lines& lines);

  const gl::Api& api_;
  std::map<ecs::Entity, std::unique_ptr<Lines>> lines_;
  std::vector<const Lines*> shown_;
  std::vector<float> staging_;
};

}  // namespace sks::render
