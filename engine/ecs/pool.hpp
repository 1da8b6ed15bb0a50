#pragma once
// One pool per component type: a sparse set plus the packed component values, their cached
// field-wise hashes and a dirty flag per value. Mutable access marks a value dirty, so the state
// hash of a tick rehashes only what changed; hash(HashMode::full) recomputes everything and must
// give the same value (tests check this every tick).

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/ecs/fields.hpp"
#include "engine/ecs/sparse_set.hpp"

namespace sks::ecs {

enum class HashMode : std::uint8_t { incremental, full };

// An owning group (group.hpp) keeps the entities that have all of its pools' components at the
// front of each of them, in the same order; the pools tell it of every change.
class GroupLink {
 public:
  virtual ~GroupLink() = default;
  virtual void on_added(Entity e) = 0;     // e was just added to an owned pool
  virtual void on_removing(Entity e) = 0;  // e is about to leave an owned pool
  virtual void on_cleared() = 0;           // an owned pool is about to be emptied
};

class PoolBase : public SparseSet {
 public:
  explicit PoolBase(const void* type_tag) : type_tag_(type_tag) {}
  virtual ~PoolBase() = default;
  virtual std::uint16_t component_id() const = 0;
  virtual const char* component_name() const = 0;
  // Identifies the component type behind the pool without a virtual call on every access.
  const void* type_tag() const { return type_tag_; }
  virtual void remove(Entity e) = 0;
  virtual void clear() = 0;
  virtual std::unique_ptr<PoolBase> clone() const = 0;
  virtual void assign_from(const PoolBase& other) = 0;
  virtual std::uint64_t hash(HashMode mode) = 0;
  // Exchanges two dense positions with their values: how an owning group sorts its pools.
  virtual void swap_positions(std::uint32_t a, std::uint32_t b) = 0;

  GroupLink* group() const { return group_; }
  void set_group(GroupLink* group) { group_ = group; }

  bool locked() const { return lock_count_ > 0; }
  void lock() { ++lock_count_; }
  void unlock() { --lock_count_; }

 protected:
  // A copy (a snapshot) belongs to no group; assigning a snapshot back keeps this pool's group.
  PoolBase(const PoolBase& other) : SparseSet(other), type_tag_(other.type_tag_) {}
  PoolBase& operator=(const PoolBase& other) {
    SparseSet::operator=(other);
    type_tag_ = other.type_tag_;
    return *this;
  }

  void require_unlocked(const char* what) const {
    if (locked())
      throw std::logic_error(std::string("cannot ") + what + " a " + component_name() +
                             " while a view over that pool iterates; defer it with World::defer");
  }

 private:
  const void* type_tag_;
  GroupLink* group_ = nullptr;
  int lock_count_ = 0;
};

template <Component T>
class Pool final : public PoolBase {
 public:
  Pool() : PoolBase(tag()) {}

  std::uint16_t component_id() const override { return T::component_id; }
  const char* component_name() const override { return T::component_name; }
  static const void* tag() {
    static const char unique = 0;
    return &unique;
  }

  template <class... Args>
  T& emplace(Entity e, Args&&... args) {
    require_unlocked("add");
    if (contains(e)) throw std::logic_error(std::string("entity already has a ") + T::component_name);
    insert_entity(e);
    values_.emplace_back(std::forward<Args>(args)...);
    value_hashes_.push_back(0);
    dirty_.push_back(1);
    if (group() == nullptr) return values_.back();
    group()->on_added(e);  // may move e towards the front
    return values_[position(e)];
  }

  void remove(Entity e) override {
    std::uint32_t pos = position(e);
    if (pos == npos) return;
    require_unlocked("remove");
    if (group() != nullptr) {
      group()->on_removing(e);
      pos = position(e);
    }
    if (pos + 1 != values_.size()) {
      values_[pos] = std::move(values_.back());
      value_hashes_[pos] = value_hashes_.back();
      dirty_[pos] = dirty_.back();
    }
    values_.pop_back();
    value_hashes_.pop_back();
    dirty_.pop_back();
    erase_entity_at(pos);
  }

  void clear() override {
    require_unlocked("clear");
    if (group() != nullptr) group()->on_cleared();
    clear_entities();
    values_.clear();
    value_hashes_.clear();
    dirty_.clear();
  }

  T& at(std::uint32_t pos) {
    dirty_[pos] = 1;
    return values_[pos];
  }
  const T& read_at(std::uint32_t pos) const { return values_[pos]; }

  void swap_positions(std::uint32_t a, std::uint32_t b) override {
    if (a == b) return;
    swap_entities(a, b);
    std::swap(values_[a], values_[b]);
    std::swap(value_hashes_[a], value_hashes_[b]);
    std::swap(dirty_[a], dirty_[b]);
  }

  std::unique_ptr<PoolBase> clone() const override { return std::make_unique<Pool>(*this); }
  void assign_from(const PoolBase& other) override { *this = static_cast<const Pool&>(other); }

  // Each (position, owner, value) triple is mixed on its own and the results are summed: no
  // serial dependency from one element to the next, so the loop runs at the multiplier's
  // throughput rather than its latency. Positions take part, so the dense order is hashed too.
  std::uint64_t hash(HashMode mode) override {
    // Raw pointers: the byte stores to dirty flags would otherwise make the compiler reload
    // every vector's bounds on each element.
    const Entity* owners = entities().data();
    const T* values = values_.data();
    std::uint64_t* value_hashes = value_hashes_.data();
    std::uint8_t* dirty = dirty_.data();
    const std::size_t count = values_.size();
    const bool full = mode == HashMode::full;
    std::uint64_t sum = 0;
    std::uint64_t salt = 0xD6E8FEB86659FD93ull;  // advances per position: the order is part of the state
    for (std::size_t pos = 0; pos < count; ++pos, salt += 0x9E3779B97F4A7C15ull) {
      if (full || dirty[pos]) {
        StateHasher value_hasher;
        hash_value(value_hasher, values[pos]);
        value_hashes[pos] = value_hasher.finish_unmixed();
        dirty[pos] = 0;
      }
      const std::uint64_t owner = (std::uint64_t{owners[pos].generation} << 32) | owners[pos].index;
      sum += StateHasher::fold_multiply(owner ^ salt, value_hashes[pos] ^ 0xA0761D6478BD642Full);
    }
    return StateHasher::combine((std::uint64_t{T::component_id} << 48) ^ count, sum);
  }

 private:
  std::vector<T> values_;
  std::vector<std::uint64_t> value_hashes_;
  std::vector<std::uint8_t> dirty_;
};

}  // namespace sks::ecs
