#pragma once
// One World and the systems that advance it, in their fixed order. step() is the tick of
// DESIGN.md: this tick's events go into the InputFrame, every system runs once, deferred
// structural changes are applied, and the tick counter moves on.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/ecs/world.hpp"
#include "engine/input/event.hpp"
#include "engine/input/input_frame.hpp"

namespace sks {

struct SystemEntry {
  const char* name;
  void (*run)(ecs::World&);
};

class Simulation {
 public:
  Simulation(std::vector<SystemEntry> systems, std::uint64_t seed) : systems_(std::move(systems)) {
    world_.seed(seed);
    world_.register_component<input::InputFrame>();
  }

  ecs::World& world() { return world_; }
  const ecs::World& world() const { return world_; }
  const std::vector<SystemEntry>& systems() const { return systems_; }

  // The tick the next step() runs; also the number of ticks run so far.
  std::uint32_t next_tick() const { return static_cast<std::uint32_t>(world_.tick()); }

  // Runs tick next_tick() on `events` (all stamped with that tick). The state hash of the tick is
  // the World's hash right after this returns.
  void step(std::span<const input::InputEvent> events) {
    world_.singleton<input::InputFrame>().events.assign(events.begin(), events.end());
    for (const SystemEntry& system : systems_) system.run(world_);
    world_.set_tick(world_.tick() + 1);
  }

 private:
  ecs::World world_;
  std::vector<SystemEntry> systems_;
};

}  // namespace sks
