#pragma once
// How a system takes what other systems asked of it: every value of a request component, in pool
// order, removed from its entity as it is taken, so a request lives within one tick and no tick's
// state holds one (components/camera_move_request.hpp, components/layout_request.hpp).

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/ecs/world.hpp"

namespace sks::ecs {

template <Component T>
std::vector<std::pair<Entity, T>> take_all(World& world) {
  std::vector<std::pair<Entity, T>> taken;
  const Pool<T>* pool = world.find_pool<T>();
  if (pool == nullptr || pool->empty()) return taken;
  for (std::uint32_t pos = 0; pos < pool->size(); ++pos) taken.emplace_back(pool->entities()[pos], pool->read_at(pos));
  for (const auto& [owner, value] : taken) world.remove<T>(owner);
  return taken;
}

}  // namespace sks::ecs
