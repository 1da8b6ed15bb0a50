#pragma once
// Puts a loaded presentation site into the World: one entity per building (Building + SceneMesh),
// per piece of scenery (Scenery + SceneMesh) and per viewpoint, in that order and each by node
// index, so the same file always gives the same entities; and the Sun and SiteClock singletons
// (where the scene says it stands, and the time it says to study, if any).

#include "engine/ecs/world.hpp"
#include "game/presentation/scene/presentation_scene.hpp"

namespace sks::game {

void add_scene_to_world(ecs::World& world, const PresentationScene& scene);

}  // namespace sks::game
