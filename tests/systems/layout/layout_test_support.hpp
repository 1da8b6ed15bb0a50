#pragma once
// Ticks of the automatic layout as the presentation runs them: the layout, then the shape system
// animating the targets it wrote.

#include <vector>

#include "components/automatic_layout.hpp"
#include "engine/ecs/world.hpp"
#include "systems/building/building_shape_system.hpp"
#include "systems/layout/automatic_layout_system.hpp"

namespace sks::layout::test {

inline void tick(ecs::World& world) {
  world.set_tick(world.tick() + 1);
  systems::run_automatic_layout(world);
  systems::shape_buildings(world);
}

// The hash of every component pool, leaving out the clock (which moves on every tick) and the
// InputFrame (the session's input).
inline std::vector<ecs::StateHashPart> component_parts(ecs::World& world) {
  std::vector<ecs::StateHashPart> parts;
  for (const ecs::StateHashPart& p : world.state_hash().parts)
    if (p.id >= 16) parts.push_back(p);
  return parts;
}

// Ticks until the layout is no longer running (or `limit` ticks); how many it took.
inline std::uint32_t run_until_done(ecs::World& world, std::uint32_t limit = 2000) {
  std::uint32_t ticks = 0;
  while (ticks < limit && world.read_singleton<AutomaticLayout>()->running()) {
    tick(world);
    ++ticks;
  }
  return ticks;
}

}  // namespace sks::layout::test
