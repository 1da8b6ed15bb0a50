#include "game/presentation/scene/scene_setup.hpp"

#include "components/site_clock.hpp"
#include "systems/sun/sun_clock_system.hpp"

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
  SiteClock& clock = world.singleton<SiteClock>();
  clock = SiteClock{};
  clock.daylight_intensity = scene.sun.intensity;
  if (!scene.site) return;
  clock.located = true;
  clock.latitude_deg = scene.site->latitude_deg;
  clock.longitude_deg = scene.site->longitude_deg;
  clock.utc_offset_hours = scene.site->utc_offset_hours;
  clock.north_deg = scene.site->north_deg;
  if (scene.site->time) systems::set_site_time(clock, *scene.site->time);
}

}  // namespace sks::game
