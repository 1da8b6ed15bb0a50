#pragma once
// What views and groups share: the lock that defers structural changes while they iterate, and
// access to a value by dense position, read-only for a const component type (leaving its cached
// hash valid) and marking it dirty otherwise.

#include <array>
#include <cstdint>
#include <type_traits>

#include "engine/ecs/pool.hpp"

namespace sks::ecs {

class World;

template <std::size_t N>
class IterationLock {
 public:
  IterationLock(World& world, std::array<PoolBase*, N> pools);
  ~IterationLock();
  IterationLock(const IterationLock&) = delete;
  IterationLock& operator=(const IterationLock&) = delete;

 private:
  World& world_;
  std::array<PoolBase*, N> pools_;
};

template <class T>
decltype(auto) value_at(Pool<std::remove_const_t<T>>* pool, std::uint32_t pos) {
  if constexpr (std::is_const_v<T>) {
    return pool->read_at(pos);
  } else {
    return pool->at(pos);
  }
}

}  // namespace sks::ecs
