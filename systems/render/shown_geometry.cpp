#include "systems/render/shown_geometry.hpp"

#include <glm/common.hpp>
#include <stdexcept>
#include <string>

namespace sks::render {

ShownGeometry shown_geometry(const ecs::World& world, ecs::Entity entity, const SceneMesh& mesh) {
  if (mesh.normals.size() != mesh.positions.size())
    throw std::logic_error("SceneMesh of entity " + std::to_string(entity.index) + ": " +
                           std::to_string(mesh.normals.size()) + " normals for " +
                           std::to_string(mesh.positions.size()) + " positions");
  const DeformedMesh* deformed = world.find_read<DeformedMesh>(entity);
  if (deformed == nullptr) return {mesh.positions, mesh.normals, nullptr};
  if (deformed->positions.size() != mesh.positions.size() || deformed->normals.size() != mesh.positions.size())
    throw std::logic_error("DeformedMesh of entity " + std::to_string(entity.index) + ": " +
                           std::to_string(deformed->positions.size()) + " positions and " +
                           std::to_string(deformed->normals.size()) + " normals for a SceneMesh of " +
                           std::to_string(mesh.positions.size()) + " vertices");
  return {deformed->positions, deformed->normals, deformed};
}

SiteBounds site_bounds(const ecs::World& world) {
  SiteBounds bounds;
  const ecs::Pool<SceneMesh>* pool = world.find_pool<SceneMesh>();
  if (pool == nullptr) return bounds;
  const std::vector<ecs::Entity>& owners = pool->entities();
  for (std::uint32_t pos = 0; pos < owners.size(); ++pos) {
    const std::span<const glm::vec3> positions = shown_geometry(world, owners[pos], pool->read_at(pos)).positions;
    if (positions.empty()) continue;
    glm::vec3 lo = positions.front(), hi = positions.front();
    for (const glm::vec3& p : positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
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
