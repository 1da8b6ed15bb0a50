#pragma once
// The entity half of a component pool: a sparse array from entity index to dense position and a
// dense array of the entities that have the component. Removal swaps the last element into the
// hole, so dense order is a deterministic function of the operations applied, not of addresses.

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/ecs/entity.hpp"

namespace sks::ecs {

class SparseSet {
 public:
  static constexpr std::uint32_t npos = 0xFFFFFFFFu;

  std::uint32_t position(Entity e) const {
    if (e.index >= sparse_.size()) return npos;
    const std::uint32_t pos = sparse_[e.index];
    return (pos < dense_.size() && dense_[pos] == e) ? pos : npos;
  }
  bool contains(Entity e) const { return position(e) != npos; }
  std::size_t size() const { return dense_.size(); }
  bool empty() const { return dense_.empty(); }
  const std::vector<Entity>& entities() const { return dense_; }

 protected:
  std::uint32_t insert_entity(Entity e) {
    if (e.index >= sparse_.size()) sparse_.resize(std::size_t{e.index} + 1, npos);
    const auto pos = static_cast<std::uint32_t>(dense_.size());
    sparse_[e.index] = pos;
    dense_.push_back(e);
    return pos;
  }
  // Moves the last entity into `pos` and drops the last slot; the caller moves its payload alike.
  void erase_entity_at(std::uint32_t pos) {
    const Entity removed = dense_[pos];
    const Entity last = dense_.back();
    dense_[pos] = last;
    sparse_[last.index] = pos;
    dense_.pop_back();
    sparse_[removed.index] = npos;
  }
  void swap_entities(std::uint32_t a, std::uint32_t b) {
    std::swap(dense_[a], dense_[b]);
    sparse_[dense_[a].index] = a;
    sparse_[dense_[b].index] = b;
  }
  void clear_entities() {
    for (const Entity e : dense_) sparse_[e.index] = npos;
    dense_.clear();
  }

 private:
  std::vector<std::uint32_t> sparse_;
  std::vector<Entity> dense_;
};

}  // namespace sks::ecs
