#include "game/scene/scene_setup.hpp"

namespace sks::game {

void add_scene_to_world(ecs::World& world, const PresentationScene& scene) {
  for (const SceneBuilding& b : scene.buildings) {
    const ecs::Entity e = world.create();
    world.emplace<Building>(e, b.building);
    world.emplace<SceneMesh>(e, b.mesh);
  }
  for (const SceneScenery& s : scene.scenery) {
    const ecs::Entity e = world.create();
    world.emplace<Scenery>(e, s.scenery);
    world.emplace<SceneMesh>(e, s.mesh);
  }
  for (const Viewpoint& v : scene.viewpoints) world.emplace<Viewpoint>(world.create(), v);
  world.singleton<Sun>() = scene.sun;
}

}  // namespace sks::game
