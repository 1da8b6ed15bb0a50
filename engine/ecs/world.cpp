#include "engine/ecs/world.hpp"

#include <string>

#include "engine/ecs/snapshot.hpp"

namespace sks::ecs {

namespace {
// A generation that reached this value retires its index instead of wrapping to a value an old
// handle might still carry.
constexpr std::uint32_t last_generation = 0xFFFFFFFFu;
}  // namespace

Entity World::create() {
  if (!free_list_.empty()) {
    const std::uint32_t index = free_list_.back();
    free_list_.pop_back();
    alive_[index] = 1;
    return Entity{index, generations_[index]};
  }
  if (generations_.size() >= Entity::null_index) throw std::length_error("World: entity table is full");
  const auto index = static_cast<std::uint32_t>(generations_.size());
  generations_.push_back(0);
  alive_.push_back(1);
  return Entity{index, 0};
}

bool World::alive(Entity e) const {
  return e.index < generations_.size() && alive_[e.index] && generations_[e.index] == e.generation;
}

void World::destroy(Entity e) {
  if (iteration_depth_ > 0) {
    deferred_.push_back([e](World& w) { w.destroy_now(e); });
    return;
  }
  destroy_now(e);
}

void World::destroy_now(Entity e) {
  if (!alive(e)) return;
  for (PoolBase* p : listed_pools_) p->remove(e);
  alive_[e.index] = 0;
  if (generations_[e.index] == last_generation - 1) {
    generations_[e.index] = last_generation;
    ++retired_count_;
    return;
  }
  ++generations_[e.index];
  free_list_.push_back(e.index);
}

void World::list_pools() {
  listed_pools_.clear();
  for (const auto& p : pools_)
    if (p) listed_pools_.push_back(p.get());
}

void World::defer(std::function<void(World&)> work) {
  if (iteration_depth_ > 0) {
    deferred_.push_back(std::move(work));
    return;
  }
  work(*this);
}

void World::end_iteration() {
  if (--iteration_depth_ > 0) return;
  // Deferred work may itself iterate and defer more; run until the queue stays empty.
  while (!deferred_.empty()) {
    std::vector<std::function<void(World&)>> batch;
    batch.swap(deferred_);
    for (auto& work : batch) work(*this);
  }
}

void World::require_alive(Entity e, const char* what) const {
  if (!alive(e))
    throw std::logic_error(std::string("cannot add ") + what + " to entity " + std::to_string(e.index) + "v" +
                           std::to_string(e.generation) + ": the handle is stale or null");
}

void World::throw_missing(Entity e, const char* what) const {
  const char* reason = alive(e) ? " has no " : " is stale or null; it has no ";
  throw std::logic_error("entity " + std::to_string(e.index) + "v" + std::to_string(e.generation) + reason + what);
}

// Summed per-index mixes, as in Pool::hash; the free list is short and hashed in order.
std::uint64_t World::entity_table_hash() const {
  std::uint64_t sum = 0;
  std::uint64_t salt = 0xD6E8FEB86659FD93ull;
  for (std::size_t i = 0; i < generations_.size(); ++i, salt += 0x9E3779B97F4A7C15ull) {
    const std::uint64_t slot = (std::uint64_t{generations_[i]} << 1) | alive_[i];
    sum += StateHasher::fold_multiply(salt, slot ^ 0xA0761D6478BD642Full);
  }
  StateHasher h(entity_table_part);
  h.add_u64(generations_.size());
  h.add_u64(sum);
  h.add_u64(free_list_.size());
  for (const std::uint32_t index : free_list_) h.add_u32(index);
  return h.finish();
}

std::uint64_t World::clock_hash() const {
  StateHasher h(clock_part);
  h.add_u64(tick_);
  h.add_u64(prng_.state());
  h.add_u64(prng_.increment());
  return h.finish();
}

StateHash World::state_hash(HashMode mode) {
  StateHash result;
  result.parts.reserve(pools_.size() + 2);
  result.parts.push_back({entity_table_part, entity_table_hash()});
  result.parts.push_back({clock_part, clock_hash()});
  std::uint64_t combined = 0x9E3779B97F4A7C15ull;
  for (const StateHashPart& part : result.parts) combined = StateHasher::combine(combined, part.hash);
  for (auto& p : pools_) {
    if (!p) continue;
    const StateHashPart part{p->component_id(), p->hash(mode)};
    result.parts.push_back(part);
    // An empty pool and a pool never made are the same state.
    if (!p->empty()) combined = StateHasher::combine(combined, (std::uint64_t{part.id} << 48) ^ part.hash);
  }
  result.combined = combined;
  return result;
}

const char* World::component_name(std::uint16_t id) const {
  if (id == entity_table_part) return "entity table";
  if (id == clock_part) return "clock and PRNG";
  if (id < pools_.size() && pools_[id]) return pools_[id]->component_name();
  return "unknown component";
}

WorldSnapshot World::snapshot() const {
  if (iteration_depth_ > 0) throw std::logic_error("cannot snapshot a World while a view iterates");
  WorldSnapshot s;
  s.generations_ = generations_;
  s.alive_ = alive_;
  s.free_list_ = free_list_;
  s.retired_count_ = retired_count_;
  s.tick_ = tick_;
  s.prng_ = prng_;
  s.pools_.resize(pools_.size());
  for (std::size_t id = 0; id < pools_.size(); ++id)
    if (pools_[id]) s.pools_[id] = pools_[id]->clone();
  for (const auto& group : groups_) s.group_sizes_.push_back(group->size());
  return s;
}

void World::restore(const WorldSnapshot& s) {
  if (iteration_depth_ > 0) throw std::logic_error("cannot restore a World while a view iterates");
  if (s.group_sizes_.size() != groups_.size())
    throw std::logic_error("cannot restore a snapshot taken before this World's groups were made");
  generations_ = s.generations_;
  alive_ = s.alive_;
  free_list_ = s.free_list_;
  retired_count_ = s.retired_count_;
  tick_ = s.tick_;
  prng_ = s.prng_;
  if (pools_.size() < s.pools_.size()) pools_.resize(s.pools_.size());
  for (std::size_t id = 0; id < pools_.size(); ++id) {
    const PoolBase* saved = id < s.pools_.size() ? s.pools_[id].get() : nullptr;
    if (saved == nullptr) {
      if (pools_[id]) pools_[id]->clear();
    } else if (pools_[id]) {
      pools_[id]->assign_from(*saved);
    } else {
      pools_[id] = saved->clone();
    }
  }
  list_pools();
  for (std::size_t i = 0; i < groups_.size(); ++i) groups_[i]->set_size(s.group_sizes_[i]);
}

}  // namespace sks::ecs
