#pragma once
// Operators as the dispatch decided them (OperatorCommand entities, components/operator_command.hpp)
// applied in stroke order: each sets its building's target deformation, is recorded for undo
// (dropping what was undone) and is destroyed.

#include "engine/ecs/world.hpp"

namespace sks::systems {

void apply_operator_commands(ecs::World& world);

}  // namespace sks::systems
