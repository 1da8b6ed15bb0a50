#include "systems/dispatch/operator_commands.hpp"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "components/building.hpp"
#include "components/operator_command.hpp"
#include "systems/dispatch/presentation_state.hpp"
#include "systems/history/undo_list.hpp"

namespace sks::systems {

void apply_operator_commands(ecs::World& world) {
  std::vector<std::pair<std::uint32_t, ecs::Entity>> commands;
  world.view<const OperatorCommand>().each([&](ecs::Entity e, const OperatorCommand& c) { commands.emplace_back(c.stroke_sequence, e); });
  if (commands.empty()) return;
  std::sort(commands.begin(), commands.end());
  PresentationMode& mode = dispatch::presentation_mode(world);
  for (const auto& [sequence, e] : commands) {
    const OperatorCommand c = world.read<OperatorCommand>(e);
    world.destroy(e);
    Building* b = world.find<Building>(c.building);
    if (b == nullptr) continue;
    // A new operator drops what was undone (the one undo mechanism; the count kept from the end).
    auto applied = static_cast<std::uint32_t>(mode.history.size() - mode.undone);
    UndoList<AppliedOperator>(mode.history, applied)
        .push({c.building, b->deformation, c.deformation}, std::numeric_limits<std::size_t>::max(), [](const AppliedOperator&, bool) {});
    mode.undone = 0;
    b->deformation = c.deformation;
  }
}

}  // namespace sks::systems
