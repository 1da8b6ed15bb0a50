#include "systems/render/shown_geometry.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>

namespace sks::render {

ShownGeometry shown_geometry(const ecs::World& world, ecs::Entity entity, const SceneMesh& mesh) {
  const MeshShape& shape = mesh.geometry();
  if (shape.normals.size() != shape.positions.size())
    throw std::logic_error("SceneMesh of entity " + std::to_string(entity.index) + ": " +
                           std::to_string(shape.normals.size()) + " normals for " +
                           std::to_string(shape.positions.size()) + " positions");
  const DeformedMesh* deformed = world.find_read<DeformedMesh>(entity);
  if (deformed == nullptr) return {shape.positions, shape.normals, mesh.transform, nullptr, mesh.lo, mesh.hi};
  if (deformed->positions.size() != shape.positions.size() || deformed->normals.size() != shape.positions.size())
    throw std::logic_error("DeformedMesh of entity " + std::to_string(entity.index) + ": " +
                           std::to_string(deformed->positions.size()) + " positions and " +
                           std::to_string(deformed->normals.size()) + " normals for a SceneMesh of " +
                           std::to_string(shape.positions.size()) + " vertices");
  ShownGeometry shown{deformed->positions, deformed->normals, glm::mat4(1.0f), deformed};
  shown.lo = glm::vec3(std::numeric_limits<float>::max());
  shown.hi = glm::vec3(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : deformed->positions) {
    shown.lo = glm::min(shown.lo, p);
    shown.hi = glm::max(shown.hi, p);
  }
  return shown;
}

SiteBounds site_bounds(const ecs::World& world) {
  SiteBounds bounds;
  const ecs::Pool<SceneMesh>* pool = world.find_pool<SceneMesh>();
  if (pool == nullptr) return bounds;
  const std::vector<ecs::Entity>& owners = pool->entities();
  for (std::uint32_t pos = 0; pos < owners.size(); ++pos) {
    const ShownGeometry shown = shown_geometry(world, owners[pos], pool->read_at(pos));
    if (shown.positions.empty()) continue;
    const glm::vec3 lo = shown.lo, hi = shown.hi;
    bounds.min = bounds.empty ? lo : glm::min(bounds.min, lo);
    bounds.max = bounds.empty ? hi : glm::max(bounds.max, hi);
    bounds.empty = false;
    if (hi.y - lo.y < flat_mesh_height) continue;
    bounds.caster_min = bounds.no_casters ? lo : glm::min(bounds.caster_min, lo);
    bounds.caster_max = bounds.no_casters ? hi : glm::max(bounds.caster_max, hi);
    bounds.no_casters = false;
  }
  return bounds;
}

}  // namespace sks::render
