#include "systems/render/edge_line_buffers.hpp"

#include "components/scene_mesh.hpp"
#include "systems/render/shown_geometry.hpp"

namespace sks::render {

namespace {

// this end (3), other end (3), normals either side (3 + 3), side (+1 or -1), smooth (0 or 1)
constexpr int floats_per_vertex = 14;
constexpr GLsizei stride = floats_per_vertex * sizeof(float);

void attribute(const gl::Api& api, GLuint location, int size, int offset) {
  api.EnableVertexAttribArray(location);
  api.VertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset * sizeof(float)));
}

}  // namespace

void EdgeLineBuffers::update(const ecs::World& world, ecs::Entity skipped) {
  shown_.clear();
  const ecs::Pool<SceneMesh>* pool = world.find_pool<SceneMesh>();
  std::map<ecs::Entity, std::unique_ptr<Lines>> kept;
  for (std::uint32_t pos = 0; pool != nullptr && pos < pool->size(); ++pos) {
    const ecs::Entity entity = pool->entities()[pos];
    if (entity == skipped) continue;
    auto found = lines_.find(entity);
    std::unique_ptr<Lines> lines;
    if (found != lines_.end()) {
      lines = std::move(found->second);
    } else {
      lines = std::make_unique<Lines>(api_);
      const SceneMesh& mesh = pool->read_at(pos);
      lines->edges = mesh_edges(mesh.geometry().positions, mesh.geometry().indices);
      lines->revision = UINT32_MAX;  // uploaded below
    }
    const DeformedMesh* deformed = world.find_read<DeformedMesh>(entity);
    if (lines->revision == UINT32_MAX || (deformed != nullptr) != lines->deformed ||
        (deformed != nullptr && deformed->revision != lines->revision))
      upload(world, entity, *lines);
    shown_.push_back(lines.get());
    kept.emplace(entity, std::move(lines));
  }
  lines_ = std::move(kept);
}

void EdgeLineBuffers::upload(const ecs::World& world, ecs::Entity entity, Lines& lines) {
  const SceneMesh& mesh = world.read<SceneMesh>(entity);
  const ShownGeometry shown = shown_geometry(world, entity, mesh);
  // Lines are drawn in world space: a shared shape's corners are placed here.
  const std::vector<glm::vec3> placed = shown.deformed != nullptr ? std::vector<glm::vec3>{} : world_positions(mesh);
  const std::span<const glm::vec3> positions = shown.deformed != nullptr ? shown.positions : std::span<const glm::vec3>(placed);
  const std::vector<std::uint32_t>& mesh_indices = mesh.geometry().indices;
  lines.deformed = shown.deformed != nullptr;
  lines.revision = lines.deformed ? shown.deformed->revision : 0;
  staging_.clear();
  staging_.reserve(lines.edges.size() * 4 * floats_per_vertex);
  std::vector<std::uint32_t> indices;
  indices.reserve(lines.edges.size() * 6);
  for (const MeshEdge& e : lines.edges) {
    const glm::vec3 a = positions[e.a];
    const glm::vec3 b = positions[e.b];
    const glm::vec3 n1 = face_normal(positions, mesh_indices, e.face_a);
    const glm::vec3 n2 = face_normal(positions, mesh_indices, e.face_b);
    const float smooth = e.kind == EdgeKind::smooth ? 1.0f : 0.0f;
    const auto base = static_cast<std::uint32_t>(staging_.size() / floats_per_vertex);
    for (int end = 0; end < 2; ++end)
      for (float side : {-1.0f, 1.0f}) {
        const glm::vec3 here = end == 0 ? a : b;
        const glm::vec3 there = end == 0 ? b : a;
        // Seen from the other end the quad's sides swap; flip them so the two ends agree.
        const float s = end == 0 ? side : -side;
        staging_.insert(staging_.end(), {here.x, here.y, here.z, there.x, there.y, there.z, n1.x, n1.y, n1.z, n2.x, n2.y, n2.z, s, smooth});
      }
    indices.insert(indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
  }
  api_.BindVertexArray(lines.array.id());
  api_.BindBuffer(GL_ARRAY_BUFFER, lines.vertices.id());
  api_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(staging_.size() * sizeof(float)), staging_.data(),
                  lines.deformed ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  attribute(api_, 0, 3, 0);
  attribute(api_, 1, 3, 3);
  attribute(api_, 2, 3, 6);
  attribute(api_, 3, 3, 9);
  attribute(api_, 4, 2, 12);
  api_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, lines.indices.id());
  api_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(), GL_STATIC_DRAW);
  api_.BindVertexArray(0);
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
  api_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  lines.index_count = static_cast<GLsizei>(indices.size());
}

}  // namespace sks::render
