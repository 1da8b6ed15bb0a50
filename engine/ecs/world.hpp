#pragma once
// The World: entity table (generations, free list), one pool per component type, the simulation
// PRNG and tick. Structural changes asked for while a view iterates (destroy, remove, deferred
// work) wait until the outermost iteration ends, so no iteration ever sees a pool shrink.

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/prng.hpp"
#include "engine/ecs/entity.hpp"
#include "engine/ecs/owning_group.hpp"
#include "engine/ecs/pool.hpp"
#include "engine/ecs/state_hash.hpp"

namespace sks::ecs {

template <class... Ts>
class View;
template <class... Ts>
class Group;
class WorldSnapshot;

class World {
 public:
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) = default;
  World& operator=(World&&) = default;
  ~World() = default;

  // Entities -----------------------------------------------------------------------------------
  Entity create();
  void destroy(Entity e);
  bool alive(Entity e) const;
  std::size_t alive_count() const { return generations_.size() - free_list_.size() - retired_count_; }

  // Components ---------------------------------------------------------------------------------
  template <Component T>
  void register_component() { pool<T>(); }

  template <Component T, class... Args>
  T& emplace(Entity e, Args&&... args) {
    require_alive(e, T::component_name);
    return pool<T>().emplace(e, std::forward<Args>(args)...);
  }

  template <Component T>
  void remove(Entity e) {
    if (iteration_depth_ > 0) {
      deferred_.push_back([e](World& w) { w.remove<T>(e); });
      return;
    }
    if (Pool<T>* p = find_pool<T>()) p->remove(e);
  }

  template <Component T>
  bool has(Entity e) const {
    const Pool<T>* p = find_pool<T>();
    return p != nullptr && p->contains(e);
  }

  // Mutable access marks the value dirty for the next state hash.
  template <Component T>
  T* find(Entity e) {
    Pool<T>* p = find_pool<T>();
    if (p == nullptr) return nullptr;
    const std::uint32_t pos = p->position(e);
    return pos == SparseSet::npos ? nullptr : &p->at(pos);
  }
  template <Component T>
  const T* find_read(Entity e) const {
    const Pool<T>* p = find_pool<T>();
    if (p == nullptr) return nullptr;
    const std::uint32_t pos = p->position(e);
    return pos == SparseSet::npos ? nullptr : &p->read_at(pos);
  }
  template <Component T>
  T& get(Entity e) {
    T* value = find<T>(e);
    if (value == nullptr) throw_missing(e, T::component_name);
    return *value;
  }
  template <Component T>
  const T& read(Entity e) const {
    const T* value = find_read<T>(e);
    if (value == nullptr) throw_missing(e, T::component_name);
    return *value;
  }

  // A singleton is the one value of its pool, living on an entity of its own.
  template <Component T>
  T& singleton() {
    Pool<T>& p = pool<T>();
    if (p.empty()) return emplace<T>(create());
    return p.at(0);
  }
  template <Component T>
  const T* read_singleton() const {
    const Pool<T>* p = find_pool<T>();
    return (p == nullptr || p->empty()) ? nullptr : &p->read_at(0);
  }

  template <class... Ts>
  View<Ts...> view();
  // Owning groups: include engine/ecs/group.hpp. Make them at set-up: a snapshot taken before a
  // group existed cannot be restored into the World.
  template <class... Ts>
  Group<Ts...> group();

  // Runs `work` now, or when the outermost iteration ends if a view is iterating.
  void defer(std::function<void(World&)> work);
  bool iterating() const { return iteration_depth_ > 0; }

  // Clock and randomness -----------------------------------------------------------------------
  std::uint64_t tick() const { return tick_; }
  void set_tick(std::uint64_t tick) { tick_ = tick; }
  Prng& prng() { return prng_; }
  void seed(std::uint64_t seed) { prng_ = Prng(seed); }

  // Hashing and snapshots ----------------------------------------------------------------------
  StateHash state_hash(HashMode mode = HashMode::incremental);
  const char* component_name(std::uint16_t id) const;
  WorldSnapshot snapshot() const;
  void restore(const WorldSnapshot& snapshot);

  template <Component T>
  Pool<T>& pool() {
    const std::uint16_t id = T::component_id;
    if (id < reserved_part_count)
      throw std::logic_error(std::string(T::component_name) + ": component ids below 16 are reserved");
    if (id >= pools_.size()) pools_.resize(std::size_t{id} + 1);
    if (!pools_[id]) {
      pools_[id] = std::make_unique<Pool<T>>();
      list_pools();
    } else if (pools_[id]->type_tag() != Pool<T>::tag()) {
      throw std::logic_error(std::string("component id ") + std::to_string(id) + " is used by both " +
                             pools_[id]->component_name() + " and " + T::component_name);
    }
    return static_cast<Pool<T>&>(*pools_[id]);
  }
  template <Component T>
  Pool<T>* find_pool() {
    const std::uint16_t id = T::component_id;
    return id < pools_.size() && pools_[id] && pools_[id]->type_tag() == Pool<T>::tag()
               ? static_cast<Pool<T>*>(pools_[id].get())
               : nullptr;
  }
  template <Component T>
  const Pool<T>* find_pool() const {
    return const_cast<World*>(this)->find_pool<T>();
  }

 private:
  template <std::size_t N>
  friend class IterationLock;
  friend class WorldSnapshot;

  void begin_iteration() { ++iteration_depth_; }
  void end_iteration();
  void destroy_now(Entity e);
  void list_pools();
  void require_alive(Entity e, const char* what) const;
  [[noreturn]] void throw_missing(Entity e, const char* what) const;
  std::uint64_t entity_table_hash() const;
  std::uint64_t clock_hash() const;

  std::vector<std::uint32_t> generations_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::uint32_t> free_list_;
  std::size_t retired_count_ = 0;
  std::vector<std::unique_ptr<PoolBase>> pools_;  // by component id: most slots are empty
  // The pools that exist, in id order, for what visits every pool of an entity (destroy): ids
  // spread into the hundreds would otherwise make each visit walk hundreds of empty slots.
  std::vector<PoolBase*> listed_pools_;
  std::vector<std::unique_ptr<OwningGroup>> groups_;  // after pools_: destroyed first
  std::vector<std::function<void(World&)>> deferred_;
  int iteration_depth_ = 0;
  std::uint64_t tick_ = 0;
  Prng prng_;
};

}  // namespace sks::ecs

#include "engine/ecs/view.hpp"
