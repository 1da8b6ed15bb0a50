#pragma once
// A full copy of a World: entity table with free list and generations, every pool, PRNG and tick.
// Restoring it and replaying the rest of the input gives the same hashes as an uninterrupted run.

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/core/prng.hpp"
#include "engine/ecs/pool.hpp"

namespace sks::ecs {

class WorldSnapshot {
 public:
  WorldSnapshot() = default;
  WorldSnapshot(WorldSnapshot&&) noexcept = default;
  WorldSnapshot& operator=(WorldSnapshot&&) noexcept = default;
  std::uint64_t tick() const { return tick_; }

 private:
  friend class World;
  std::vector<std::uint32_t> generations_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::uint32_t> free_list_;
  std::size_t retired_count_ = 0;
  std::vector<std::unique_ptr<PoolBase>> pools_;
  std::vector<std::size_t> group_sizes_;
  std::uint64_t tick_ = 0;
  Prng prng_;
};

}  // namespace sks::ecs
