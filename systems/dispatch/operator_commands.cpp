#include "systems/dispatch/operator_commands.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "components/building.hpp"
#include "components/operator_command.hpp"
#include "systems/dispatch/presentation_state.hpp"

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
    mode.history.resize(mode.history.size() - mode.undone);  // a new operator drops what was undone
    mode.undone = 0;
    mode.history.push_back({c.building, b->deformation, c.deformation});
    b->deformation = c.deformation;
  }
}

}  // namespace sks::systems
