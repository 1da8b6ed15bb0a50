#pragma once
// The state of an owning group: the entities that have every owned component sit at positions
// [0, size) of each owned pool, in the same order, so iterating them needs no lookups at all
// (EnTT's full-owning group). Adding or removing an owned component swaps the entity across the
// group's edge. A pool can belong to one group; groups are made at set-up, before snapshots.

#include <cstdint>
#include <vector>

#include "engine/ecs/pool.hpp"

namespace sks::ecs {

class OwningGroup final : public GroupLink {
 public:
  // Takes the pools over and sorts the entities they already share to the front, in the dense
  // order of the first pool: a deterministic function of their current state.
  explicit OwningGroup(std::vector<PoolBase*> pools, std::vector<std::uint16_t> ids)
      : pools_(std::move(pools)), ids_(std::move(ids)) {
    for (PoolBase* pool : pools_) pool->set_group(this);
    const std::vector<Entity> candidates = pools_.front()->entities();
    for (const Entity e : candidates) on_added(e);
  }
  ~OwningGroup() override {
    for (PoolBase* pool : pools_) pool->set_group(nullptr);
  }
  OwningGroup(const OwningGroup&) = delete;
  OwningGroup& operator=(const OwningGroup&) = delete;

  std::size_t size() const { return size_; }
  void set_size(std::size_t size) { size_ = size; }  // restoring a snapshot of the same pools
  const std::vector<std::uint16_t>& ids() const { return ids_; }

  void on_added(Entity e) override {
    for (const PoolBase* pool : pools_)
      if (!pool->contains(e)) return;
    if (pools_.front()->position(e) < size_) return;  // already in
    const auto edge = static_cast<std::uint32_t>(size_);
    for (PoolBase* pool : pools_) pool->swap_positions(pool->position(e), edge);
    ++size_;
  }

  void on_removing(Entity e) override {
    const std::uint32_t pos = pools_.front()->position(e);
    if (pos == SparseSet::npos || pos >= size_) return;
    --size_;
    const auto edge = static_cast<std::uint32_t>(size_);
    for (PoolBase* pool : pools_) pool->swap_positions(pool->position(e), edge);
  }

  void on_cleared() override { size_ = 0; }

 private:
  std::vector<PoolBase*> pools_;
  std::vector<std::uint16_t> ids_;  // ascending: identifies the group
  std::size_t size_ = 0;
};

}  // namespace sks::ecs
