#include "systems/render/scene_mesh_buffers.hpp"

#include <algorithm>
#include <span>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>

#include "systems/render/shown_geometry.hpp"

namespace sks::render {

namespace {
constexpr GLsizei vertex_stride = 8 * sizeof(float);

// Parts past the indices would draw outside the index buffer.
std::vector<SurfacePart> checked_parts(ecs::Entity entity, const MeshShape& shape) {
  const auto count = static_cast<std::uint32_t>(shape.indices.size());
  if (shape.parts.empty()) return {SurfacePart{0, count, SurfaceMaterial{}}};
  for (const SurfacePart& part : shape.parts)
    if (part.first_index > count || part.index_count > count - part.first_index)
      throw std::logic_error("SceneMesh of entity " + std::to_string(entity.index) + ": a part runs past its " +
                             std::to_string(count) + " indices");
  return shape.parts;
}
}  // namespace

bool SceneMeshBuffers::update(const ecs::World& world) {
  const ecs::Pool<SceneMesh>* pool = world.find_pool<SceneMesh>();
  const std::size_t count = pool != nullptr ? pool->size() : 0;
  std::map<ecs::Entity, std::unique_ptr<Mesh>> previous;
  for (std::unique_ptr<Mesh>& mesh : meshes_) previous.emplace(mesh->entity, std::move(mesh));
  bool changed = false;  // set by a mesh that came, went or moved
  std::vector<std::unique_ptr<Mesh>> next;
  next.reserve(count);
  changed_box_ = {};
  const auto note_changed = [&](const Mesh& mesh) {
    changed_box_.lo = glm::min(changed_box_.lo, mesh.centre - mesh.half_size);
    changed_box_.hi = glm::max(changed_box_.hi, mesh.centre + mesh.half_size);
    changed_box_.empty = false;
  };
  for (std::uint32_t pos = 0; pos < count; ++pos) {
    const ecs::Entity entity = pool->entities()[pos];
    const SceneMesh& scene_mesh = pool->read_at(pos);
    const auto found = previous.find(entity);
    if (found == previous.end()) {
      next.push_back(make_mesh(world, entity, scene_mesh));
      note_changed(*next.back());
      changed = true;
      continue;
    }
    std::unique_ptr<Mesh> mesh = std::move(found->second);
    previous.erase(found);
    const DeformedMesh* deformed = world.find_read<DeformedMesh>(entity);
    if ((deformed != nullptr) != mesh->deformed() || (deformed != nullptr && deformed->revision != mesh->revision)) {
      note_changed(*mesh);  // where it was
      show(world, scene_mesh, *mesh);
      note_changed(*mesh);  // and where it is
      changed = true;
    }
    next.push_back(std::move(mesh));
  }
  for (const auto& [entity, gone] : previous) {
    note_changed(*gone);
    changed = true;
  }
  meshes_ = std::move(next);
  previous.clear();  // the shapes only they drew are released here
  std::erase_if(shapes_, [](const auto& entry) { return entry.second.expired(); });
  return changed;
}

std::size_t SceneMeshBuffers::shape_count() const { return shapes_.size(); }

std::shared_ptr<const SceneMeshBuffers::Shape> SceneMeshBuffers::shape_of(ecs::Entity entity, const SceneMesh& scene_mesh) {
  const MeshShape& source = scene_mesh.geometry();
  if (std::shared_ptr<const Shape> uploaded = shapes_[&source].lock()) return uploaded;
  // An index past the vertices would make the GPU read outside the buffer.
  if (!source.indices.empty() && *std::max_element(source.indices.begin(), source.indices.end()) >= source.positions.size())
    throw std::logic_error("SceneMesh of entity " + std::to_string(entity.index) + ": an index is past its " +
                           std::to_string(source.positions.size()) + " vertices");
  if (source.normals.size() != source.positions.size())
    throw std::logic_error("SceneMesh of entity " + std::to_string(entity.index) + ": " + std::to_string(source.normals.size()) +
                           " normals for " + std::to_string(source.positions.size()) + " positions");
  auto shape = std::make_shared<Shape>(api_);
  shape->source = scene_mesh.shape;
  shape->parts = checked_parts(entity, source);
  upload(shape->geometry, source.positions, source.normals, source, false);
  describe_vertices(shape->geometry, shape->geometry.indices.id());
  // Within its vertex array, whose state the element buffer binding is.
  api_.BindVertexArray(shape->geometry.array.id());
  api_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(source.indices.size() * sizeof(std::uint32_t)),
                  source.indices.data(), GL_STATIC_DRAW);
  api_.BindVertexArray(0);
  shapes_[&source] = shape;
  return shape;
}

std::unique_ptr<SceneMeshBuffers::Mesh> SceneMeshBuffers::make_mesh(const ecs::World& world, ecs::Entity entity,
                                                                    const SceneMesh& scene_mesh) {
  auto mesh = std::make_unique<Mesh>();
  mesh->entity = entity;
  mesh->shape = shape_of(entity, scene_mesh);
  show(world, scene_mesh, *mesh);
  return mesh;
}

void SceneMeshBuffers::show(const ecs::World& world, const SceneMesh& scene_mesh, Mesh& mesh) {
  const ShownGeometry shown = shown_geometry(world, mesh.entity, scene_mesh);
  mesh.centre = 0.5f * (shown.lo + shown.hi);
  mesh.half_size = glm::max(0.5f * (shown.hi - shown.lo), glm::vec3(0.0f));
  if (shown.positions.empty()) mesh.centre = glm::vec3(0.0f);
  mesh.model = shown.transform;
  if (shown.deformed == nullptr) {
    mesh.own.reset();
    mesh.revision = 0;
    return;
  }
  mesh.revision = shown.deformed->revision;
  if (mesh.own == nullptr) {
    mesh.own = std::make_unique<Geometry>(api_);
    upload(*mesh.own, shown.positions, shown.normals, scene_mesh.geometry(), true);
    describe_vertices(*mesh.own, mesh.shape->geometry.indices.id());
    return;
  }
  upload(*mesh.own, shown.positions, shown.normals, scene_mesh.geometry(), true);
}

void SceneMeshBuffers::upload(const Geometry& geometry, std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                              const MeshShape& shape, bool dynamic) {
  staging_.clear();
  staging_.reserve(positions.size() * 8);
  const bool has_uvs = shape.uvs.size() == positions.size();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3 p = positions[i];
    const glm::vec3 n = normals[i];
    const glm::vec2 uv = has_uvs ? shape.uvs[i] : glm::vec2(0.0f);
    staging_.insert(staging_.end(), {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y});
  }
  // A deformed building changes again and again; a shape never does.
  api_.BindBuffer(GL_ARRAY_BUFFER, geometry.vertices.id());
  api_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(staging_.size() * sizeof(float)), staging_.data(),
                  dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
  ++upload_count_;
}

void SceneMeshBuffers::describe_vertices(const Geometry& geometry, GLuint index_buffer) {
  api_.BindVertexArray(geometry.array.id());
  api_.BindBuffer(GL_ARRAY_BUFFER, geometry.vertices.id());
  api_.EnableVertexAttribArray(0);
  api_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, vertex_stride, nullptr);
  api_.EnableVertexAttribArray(1);
  api_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, vertex_stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  api_.EnableVertexAttribArray(2);
  api_.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, vertex_stride, reinterpret_cast<const void*>(6 * sizeof(float)));
  // The model matrix advances once per instance; its buffer and offset are given at each draw.
  for (GLuint column = 0; column < 4; ++column) {
    api_.EnableVertexAttribArray(model_attribute + column);
    api_.VertexAttribDivisor(model_attribute + column, 1);
  }
  // The element buffer binding is part of the vertex array's state.
  api_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer);
  api_.BindVertexArray(0);
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
  api_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

}  // namespace sks::render
