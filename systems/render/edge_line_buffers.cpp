#include "systems/render/edge_line_buffers.hpp"

#include "components/deformed_mesh.hpp"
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
  std::map<ecs::Entity, Entry> kept;
  for (std::uint32_t pos = 0; pool != nullptr && pos < pool->size(); ++pos) {
    const ecs::Entity entity = pool->entities()[pos];
    if (entity == skipped) continue;
    const SceneMesh& mesh = pool->read_at(pos);
    const auto found = entries_.find(entity);
    Entry entry;
    if (found != entries_.end()) entry = std::move(found->second);
    else entry.shape = shape_lines(mesh);
    const DeformedMesh* deformed = world.find_read<DeformedMesh>(entity);
    if (deformed == nullptr) {
      entry.own.reset();
    } else if (entry.own == nullptr || deformed->revision != entry.revision) {
      const ShownGeometry shown = shown_geometry(world, entity, mesh);
      if (entry.own == nullptr) entry.own = std::make_unique<Lines>(api_);
      upload(*entry.own, entry.shape->edges, shown.positions, mesh.geometry().indices, true);
      entry.revision = deformed->revision;
    }
    shown_.push_back(entry.own != nullptr ? Drawn{entry.own.get(), glm::mat4(1.0f)} : Drawn{&entry.shape->lines, mesh.transform});
    kept.emplace(entity, std::move(entry));
  }
  entries_ = std::move(kept);
  std::erase_if(shapes_, [](const auto& e) { return e.second.expired(); });
}

std::shared_ptr<const EdgeLineBuffers::ShapeLines> EdgeLineBuffers::shape_lines(const SceneMesh& mesh) {
  const MeshShape& source = mesh.geometry();
  if (std::shared_ptr<const ShapeLines> made = shapes_[&source].lock()) return made;
  auto made = std::make_shared<ShapeLines>(api_);
  made->source = mesh.shape;
  made->edges = mesh_edges(source.positions, source.indices);
  upload(made->lines, made->edges, source.positions, source.indices, false);
  shapes_[&source] = made;
  return made;
}

void EdgeLineBuffers::upload(Lines& lines, const std::vector<MeshEdge>& edges, std::span<const glm::vec3> positions,
                             const std::vector<std::uint32_t>& mesh_indices, bool dynamic) {
  staging_.clear();
  staging_.reserve(edges.size() * 4 * floats_per_vertex);
  std::vector<std::uint32_t> indices;
  indices.reserve(edges.size() * 6);
  for (const MeshEdge& e : edges) {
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
                  dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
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
  ++upload_count_;
}

}  // namespace sks::render
