#include "systems/render/scene_mesh_buffers.hpp"

#include <algorithm>
#include <map>
#include <span>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>

#include "components/scene_mesh.hpp"
#include "systems/render/shown_geometry.hpp"

namespace sks::render {

namespace {
constexpr GLsizei vertex_stride = 8 * sizeof(float);

// Parts past the indices would draw outside the index buffer.
std::vector<SurfacePart> checked_parts(ecs::Entity entity, const SceneMesh& scene_mesh) {
  const auto count = static_cast<std::uint32_t>(scene_mesh.indices.size());
  if (scene_mesh.parts.empty()) return {SurfacePart{0, count, SurfaceMaterial{}}};
  for (const SurfacePart& part : scene_mesh.parts)
    if (part.first_index > count || part.index_count > count - part.first_index)
      throw std::logic_error("SceneMesh of entity " + std::to_string(entity.index) + ": a part runs past its " +
                             std::to_string(count) + " indices");
  return scene_mesh.parts;
}

struct Bounds {
  glm::vec3 centre{0.0f};
  glm::vec3 half_size{0.0f};
};

Bounds bounds_of(std::span<const glm::vec3> positions) {
  if (positions.empty()) return {};
  glm::vec3 lo = positions.front();
  glm::vec3 hi = lo;
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return {0.5f * (lo + hi), 0.5f * (hi - lo)};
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
    if ((deformed != nullptr) != mesh->deformed || (deformed != nullptr && deformed->revision != mesh->revision)) {
      note_changed(*mesh);  // where it was
      upload_vertices(world, scene_mesh, *mesh);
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
  return changed;
}

std::unique_ptr<SceneMeshBuffers::Mesh> SceneMeshBuffers::make_mesh(const ecs::World& world, ecs::Entity entity,
                                                                    const SceneMesh& scene_mesh) {
  // An index past the vertices would make the GPU read outside the buffer.
  if (!scene_mesh.indices.empty() &&
      *std::max_element(scene_mesh.indices.begin(), scene_mesh.indices.end()) >= scene_mesh.positions.size())
    throw std::logic_error("SceneMesh of entity " + std::to_string(entity.index) + ": an index is past its " +
                           std::to_string(scene_mesh.positions.size()) + " vertices");
  auto mesh = std::make_unique<Mesh>(api_);
  mesh->entity = entity;
  mesh->parts = checked_parts(entity, scene_mesh);
  api_.BindVertexArray(mesh->array.id());
  api_.BindBuffer(GL_ARRAY_BUFFER, mesh->vertices.id());
  api_.EnableVertexAttribArray(0);
  api_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, vertex_stride, nullptr);
  api_.EnableVertexAttribArray(1);
  api_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, vertex_stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  api_.EnableVertexAttribArray(2);
  api_.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, vertex_stride, reinterpret_cast<const void*>(6 * sizeof(float)));
  // The element buffer binding is part of the vertex array's state.
  api_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh->indices.id());
  api_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene_mesh.indices.size() * sizeof(std::uint32_t)),
                  scene_mesh.indices.data(), GL_STATIC_DRAW);
  api_.BindVertexArray(0);
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
  api_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  upload_vertices(world, scene_mesh, *mesh);
  return mesh;
}

void SceneMeshBuffers::upload_vertices(const ecs::World& world, const SceneMesh& scene_mesh, Mesh& mesh) {
  const ShownGeometry shown = shown_geometry(world, mesh.entity, scene_mesh);
  mesh.deformed = shown.deformed != nullptr;
  mesh.revision = mesh.deformed ? shown.deformed->revision : 0;
  staging_.clear();
  staging_.reserve(shown.positions.size() * 8);
  const Bounds bounds = bounds_of(shown.positions);
  mesh.centre = bounds.centre;
  mesh.half_size = bounds.half_size;
  const bool has_uvs = scene_mesh.uvs.size() == shown.positions.size();
  for (std::size_t i = 0; i < shown.positions.size(); ++i) {
    const glm::vec3 p = shown.positions[i];
    const glm::vec3 n = shown.normals[i];
    const glm::vec2 uv = has_uvs ? scene_mesh.uvs[i] : glm::vec2(0.0f);
    staging_.insert(staging_.end(), {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y});
  }
  // A deformed building changes again and again; a static one never does.
  api_.BindBuffer(GL_ARRAY_BUFFER, mesh.vertices.id());
  api_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(staging_.size() * sizeof(float)), staging_.data(),
                  mesh.deformed ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
  ++upload_count_;
}

}  // namespace sks::render
