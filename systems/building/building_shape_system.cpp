#include "systems/building/building_shape_system.hpp"

#include <vector>

#include "components/building.hpp"
#include "components/deformed_mesh.hpp"
#include "components/scene_mesh.hpp"
#include "components/shown_deformation.hpp"
#include "systems/building/building_frame.hpp"
#include "systems/building/deformation_easing.hpp"
#include "systems/building/skeleton_deformation.hpp"

namespace sks::systems {

namespace {

bool at_rest(const BuildingDeformation& d) { return d == BuildingDeformation{}; }

// A building at rest is drawn as its shared shape; only a deformed one holds geometry of its own.
void reshape(ecs::World& world, ecs::Entity e, const BuildingDeformation& shown) {
  if (at_rest(shown)) {
    world.remove<DeformedMesh>(e);
    return;
  }
  const SceneMesh& rest = world.read<SceneMesh>(e);
  const std::vector<glm::vec3> positions = world_positions(rest);
  const std::vector<glm::vec3> normals = world_normals(rest);
  const building::SkeletonDeformation deformation(building::fit_building_frame(positions), shown);
  DeformedMesh* mesh = world.find<DeformedMesh>(e);
  if (mesh == nullptr) mesh = &world.emplace<DeformedMesh>(e);
  building::deform_mesh(deformation, positions, normals, mesh->positions, mesh->normals);
  ++mesh->revision;
}

}  // namespace

void shape_buildings(ecs::World& world) {
  std::vector<ecs::Entity> buildings;
  world.view<const Building, const SceneMesh>().each([&](ecs::Entity e, const Building&, const SceneMesh&) { buildings.push_back(e); });
  for (const ecs::Entity e : buildings) {
    const BuildingDeformation& target = world.read<Building>(e).deformation;
    const ShownDeformation* shown = world.find_read<ShownDeformation>(e);
    if (shown == nullptr) {
      // A building appears as its file left it: no animation from the rest shape.
      world.emplace<ShownDeformation>(e, ShownDeformation{target});
      reshape(world, e, target);
      continue;
    }
    if (shown->deformation == target && world.has<DeformedMesh>(e) != at_rest(target)) continue;
    const BuildingDeformation next = building::ease_toward(shown->deformation, target);
    world.find<ShownDeformation>(e)->deformation = next;
    reshape(world, e, next);
  }
}

}  // namespace sks::systems
