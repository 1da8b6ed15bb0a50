#pragma once
// Every tick, each building's ShownDeformation eases toward its Building's target deformation
// (deformation_easing.hpp), and where it changed, or the building has no DeformedMesh yet, its
// SceneMesh is deformed along its skeleton again (skeleton_deformation.hpp). A building at rest
// costs one comparison: nothing is rebuilt and nothing it holds is touched.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void shape_buildings(ecs::World& world);

}  // namespace sks::systems
