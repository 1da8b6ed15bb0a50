#pragma once
// The state hash of a World at one tick: one part per slice of state (the entity table, the clock
// and PRNG, each component pool), combined in id order. Keeping the parts lets a replay name the
// component that diverged, not just the tick.

#include <cstdint>
#include <vector>

namespace sks::ecs {

// Part ids below 16 are the World's own; component ids start at 16.
inline constexpr std::uint16_t entity_table_part = 0;
inline constexpr std::uint16_t clock_part = 1;
inline constexpr std::uint16_t reserved_part_count = 16;

struct StateHashPart {
  std::uint16_t id = 0;
  std::uint64_t hash = 0;
  friend bool operator==(const StateHashPart&, const StateHashPart&) = default;
};

struct StateHash {
  std::uint64_t combined = 0;
  std::vector<StateHashPart> parts;  // ascending id
};

}  // namespace sks::ecs
