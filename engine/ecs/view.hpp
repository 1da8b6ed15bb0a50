#pragma once
// A view over the entities that have every listed component. It walks the smallest pool and looks
// the others up, so its cost follows the rarest component. A const component type gives read-only
// access and leaves the value's cached hash alone. Order: the dense order of the walked pool.

#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "engine/ecs/iteration.hpp"
#include "engine/ecs/world.hpp"

namespace sks::ecs {

template <class... Ts>
class View {
  static_assert(sizeof...(Ts) > 0, "a view needs at least one component");

 public:
  explicit View(World& world) : world_(&world), pools_{&world.pool<std::remove_const_t<Ts>>()...} {}

  // f(Entity, Ts&...) or f(Ts&...).
  template <class F>
  void each(F&& f) {
    const std::size_t lead = smallest_pool();
    const IterationLock<sizeof...(Ts)> lock(*world_, std::apply([](auto*... p) {
      return std::array<PoolBase*, sizeof...(Ts)>{p...};
    }, pools_));
    dispatch(lead, f, std::index_sequence_for<Ts...>{});
  }

  std::size_t size_hint() const { return std::get<0>(pools_)->size(); }

 private:
  std::size_t smallest_pool() const {
    const std::array<std::size_t, sizeof...(Ts)> sizes{std::get<Pool<std::remove_const_t<Ts>>*>(pools_)->size()...};
    std::size_t best = 0;
    for (std::size_t i = 1; i < sizes.size(); ++i)
      if (sizes[i] < sizes[best]) best = i;
    return best;
  }

  template <class F, std::size_t... I>
  void dispatch(std::size_t lead, F& f, std::index_sequence<I...>) {
    ((lead == I ? walk<I>(f, std::index_sequence_for<Ts...>{}) : void()), ...);
  }

  template <std::size_t Lead, class F, std::size_t... I>
  void walk(F& f, std::index_sequence<I...>) {
    auto* lead_pool = std::get<Lead>(pools_);
    const std::vector<Entity>& entities = lead_pool->entities();
    const std::size_t count = entities.size();
    for (std::size_t i = 0; i < count; ++i) {
      const Entity e = entities[i];
      std::array<std::uint32_t, sizeof...(Ts)> pos{
          (I == Lead ? static_cast<std::uint32_t>(i) : std::get<I>(pools_)->position(e))...};
      const bool missing = (... || (pos[I] == SparseSet::npos));
      if (missing) continue;
      invoke(f, e, value_at<Ts>(std::get<I>(pools_), pos[I])...);
    }
  }

  template <class F, class... Args>
  static void invoke(F& f, Entity e, Args&&... args) {
    if constexpr (std::is_invocable_v<F&, Entity, Args...>) {
      f(e, std::forward<Args>(args)...);
    } else {
      f(std::forward<Args>(args)...);
    }
  }

  World* world_;
  std::tuple<Pool<std::remove_const_t<Ts>>*...> pools_;
};

template <class... Ts>
View<Ts...> World::view() {
  return View<Ts...>(*this);
}

template <std::size_t N>
IterationLock<N>::IterationLock(World& world, std::array<PoolBase*, N> pools) : world_(world), pools_(pools) {
  world_.begin_iteration();
  for (PoolBase* p : pools_) p->lock();
}

template <std::size_t N>
IterationLock<N>::~IterationLock() {
  for (PoolBase* p : pools_) p->unlock();
  world_.end_iteration();
}

}  // namespace sks::ecs
