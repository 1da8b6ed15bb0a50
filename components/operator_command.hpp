#pragma once
// A deformation the dispatch asks for, as an entity of its own for one tick: the gesture's
// meaning decided (which building, which operator, the deformation it should get), not yet
// applied. apply_operator_commands applies it, records it for undo and removes it.

#include <cstdint>
#include <tuple>

#include "components/component_ids.hpp"
#include "components/building.hpp"
#include "engine/ecs/entity.hpp"

namespace sks {

enum class Operator : std::uint8_t { stretch, shrink, bend_left, bend_right, twist_clockwise, twist_anticlockwise, inflate, deflate };

struct OperatorCommand {
  static constexpr std::uint16_t component_id = component_ids::operator_command;
  static constexpr const char* component_name = "OperatorCommand";

  ecs::Entity building;
  Operator operation = Operator::stretch;
  BuildingDeformation deformation;    // the target it sets
  std::uint32_t stroke_sequence = 0;  // the stroke it came from: commands apply in stroke order

  static constexpr auto fields() {
    return std::make_tuple(&OperatorCommand::building, &OperatorCommand::operation, &OperatorCommand::deformation,
                           &OperatorCommand::stroke_sequence);
  }
};

}  // namespace sks
