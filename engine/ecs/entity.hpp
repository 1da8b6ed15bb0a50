#pragma once
// Entity handle: an index into the World's entity table plus the generation that index had when
// the handle was made. Destroying an entity bumps the generation, so an old handle never aliases
// the entity that later reuses its index. Plain data: components may hold handles.

#include <compare>
#include <cstdint>

namespace sks::ecs {

struct Entity {
  static constexpr std::uint32_t null_index = 0xFFFFFFFFu;

  std::uint32_t index = null_index;
  std::uint32_t generation = 0;

  constexpr bool is_null() const { return index == null_index; }
  friend constexpr bool operator==(Entity, Entity) = default;
  friend constexpr auto operator<=>(Entity, Entity) = default;
};

inline constexpr Entity null_entity{};

}  // namespace sks::ecs
