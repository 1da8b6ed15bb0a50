#pragma once
// Iteration over an owning group: f(Entity, Ts&...) or f(Ts&...) for each entity that has every
// component, walking the front of the packed arrays directly. Twice as fast as a view over the
// same pools (tools/bench), at the price of swaps when owned components are added or removed.

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "engine/ecs/iteration.hpp"
#include "engine/ecs/owning_group.hpp"
#include "engine/ecs/world.hpp"

namespace sks::ecs {

template <class... Ts>
class Group {
 public:
  Group(World& world, const OwningGroup& state)
      : world_(&world), state_(&state), pools_{&world.pool<std::remove_const_t<Ts>>()...} {}

  std::size_t size() const { return state_->size(); }

  template <class F>
  void each(F&& f) {
    const IterationLock<sizeof...(Ts)> lock(*world_, std::apply([](auto*... p) {
      return std::array<PoolBase*, sizeof...(Ts)>{p...};
    }, pools_));
    walk(f, std::index_sequence_for<Ts...>{});
  }

 private:
  template <class F, std::size_t... I>
  void walk(F& f, std::index_sequence<I...>) {
    const std::size_t count = state_->size();
    const Entity* entities = std::get<0>(pools_)->entities().data();
    for (std::size_t i = 0; i < count; ++i) {
      const auto pos = static_cast<std::uint32_t>(i);
      if constexpr (std::is_invocable_v<F&, Entity, Ts&...>) {
        f(entities[i], value_at<Ts>(std::get<I>(pools_), pos)...);
      } else {
        f(value_at<Ts>(std::get<I>(pools_), pos)...);
      }
    }
  }

  World* world_;
  const OwningGroup* state_;
  std::tuple<Pool<std::remove_const_t<Ts>>*...> pools_;
};

template <class... Ts>
Group<Ts...> World::group() {
  static_assert(sizeof...(Ts) >= 2, "a group owns two or more components");
  std::vector<std::uint16_t> ids{std::remove_const_t<Ts>::component_id...};
  std::sort(ids.begin(), ids.end());
  for (const auto& existing : groups_)
    if (existing->ids() == ids) return Group<Ts...>(*this, *existing);
  std::vector<PoolBase*> pools{&pool<std::remove_const_t<Ts>>()...};
  for (PoolBase* p : pools)
    if (p->group() != nullptr)
      throw std::logic_error(std::string(p->component_name()) + " is already owned by another group");
  if (iteration_depth_ > 0) throw std::logic_error("cannot make a group while a view iterates");
  groups_.push_back(std::make_unique<OwningGroup>(std::move(pools), std::move(ids)));
  return Group<Ts...>(*this, *groups_.back());
}

}  // namespace sks::ecs
