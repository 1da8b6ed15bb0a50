#include "game/presentation/scene/scene_setup.hpp"

#include <glm/mat3x3.hpp>

#include "components/drawn_building.hpp"
#include "components/site_clock.hpp"
#include "systems/sun/sun_clock_system.hpp"

namespace sks::game {

namespace {

bool only_moves(const glm::mat4& m) { return glm::mat3(m) == glm::mat3(1.0f); }

// A shape drawn in the studio or designed on the ground can be shaped again in design mode where
// its node only moves it: a footprint's pixels are the ground's at its scale.
void add_drawn_shape(ecs::World& world, ecs::Entity e, const SceneBuilding& b) {
  if (!b.drawn || !only_moves(b.mesh.transform)) return;
  const glm::vec4 origin = b.mesh.transform[3];
  world.emplace<DrawnBuilding>(e, DrawnBuilding{b.drawn->skeleton, b.drawn->metres_per_pixel, b.drawn->height.value_or(0.0),
                                                glm::dvec2(origin.x, origin.z), b.drawn->origin_pixel, b.drawn->profile});
}

}  // namespace

void add_scene_to_world(ecs::World& world, const PresentationScene& scene) {
  for (const SceneBuilding& b : scene.buildings) {
    const ecs::Entity e = world.create();
    world.emplace<Building>(e, b.building);
    world.emplace<SceneMesh>(e, b.mesh);
    add_drawn_shape(world, e, b);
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
