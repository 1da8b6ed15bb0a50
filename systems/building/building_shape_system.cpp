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

void rebuild(ecs::World& world, ecs::Entity e, const BuildingDeformation& shown) {
  const SceneMesh& rest = world.read<SceneMesh>(e);
  const building::SkeletonDeformation deformation(building::fit_building_frame(rest.positions), shown);
  DeformedMesh* mesh = world.find<DeformedMesh>(e);
  if (mesh == nullptr) mesh = &world.emplace<DeformedMesh>(e);
  building::deform_mesh(deformation, rest.positions, rest.normals, mesh->positions, mesh->normals);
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
      rebuild(world, e, target);
      continue;
    }
    if (shown->deformation == target && world.has<DeformedMesh>(e)) continue;
    const BuildingDeformation next = building::ease_toward(shown->deformation, target);
    world.find<ShownDeformation>(e)->deformation = next;
    rebuild(world, e, next);
  }
}

}  // namespace sks::systems
