#pragma once
// Every tick, each building's ShownDeformation eases toward its Building's target deformation
// (deformation_easing.hpp), and where it changed, its SceneMesh is deformed along its skeleton
// again (skeleton_deformation.hpp) into a DeformedMesh of its own. Shown undeformed, a building
// holds no DeformedMesh: it is drawn as the shape it shares with every node of the same mesh.
// A building whose shown deformation has reached its target costs one comparison.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void shape_buildings(ecs::World& world);

}  // namespace sks::systems
