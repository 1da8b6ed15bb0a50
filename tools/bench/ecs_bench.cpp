#include <benchmark/benchmark.h>

#include <tuple>
#include <vector>

#include "engine/ecs/group.hpp"
#include "engine/ecs/world.hpp"
#include "tests/engine/ecs/test_components.hpp"

namespace sks::bench {

using test::Position;
using test::Velocity;
namespace {

constexpr std::int64_t million = 1 << 20;

void fill(ecs::World& world, std::int64_t count) {
  for (std::int64_t i = 0; i < count; ++i) {
    const ecs::Entity e = world.create();
    world.emplace<Position>(e, Position{{static_cast<float>(i), 0.0f}});
    world.emplace<Velocity>(e);
  }
}

void BM_CreateEntitiesWithTwoComponents(benchmark::State& state) {
  for (auto _ : state) {
    ecs::World world;
    fill(world, state.range(0));
    benchmark::DoNotOptimize(world.alive_count());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CreateEntitiesWithTwoComponents)->Arg(million)->Unit(benchmark::kMillisecond);

// A component of a session's sort at a high id: a real World's pools are spread over ids 16 to 80.
struct FarTag {
  static constexpr std::uint16_t component_id = 250;
  static constexpr const char* component_name = "FarTag";
  std::uint8_t value = 0;
  static constexpr auto fields() { return std::make_tuple(&FarTag::value); }
};

// Destroying entities of two components in a World whose pools reach id 250, as EnTT's destroy
// benchmark does (create in the loop's pause, destroy timed).
void BM_DestroyEntitiesWithTwoComponents(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    ecs::World world;
    world.register_component<FarTag>();
    fill(world, state.range(0));
    std::vector<ecs::Entity> entities = world.pool<Velocity>().entities();
    state.ResumeTiming();
    for (const ecs::Entity e : entities) world.destroy(e);
    benchmark::DoNotOptimize(world.alive_count());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_DestroyEntitiesWithTwoComponents)->Arg(million)->Unit(benchmark::kMillisecond);

void BM_ViewIteratePositionPlusVelocity(benchmark::State& state) {
  ecs::World world;
  fill(world, state.range(0));
  const float dt = 1.0f / 60.0f;
  for (auto _ : state) {
    world.view<Position, const Velocity>().each([dt](Position& p, const Velocity& v) { p.value += v.value * dt; });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ViewIteratePositionPlusVelocity)->Arg(million)->Unit(benchmark::kMillisecond);

void BM_RemoveAndAddOneComponent(benchmark::State& state) {
  ecs::World world;
  fill(world, state.range(0));
  std::vector<ecs::Entity> entities = world.pool<Velocity>().entities();
  for (auto _ : state) {
    for (const ecs::Entity e : entities) world.remove<Position>(e);
    for (const ecs::Entity e : entities) world.emplace<Position>(e);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_RemoveAndAddOneComponent)->Arg(million)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench

namespace sks::bench {

using test::Position;
using test::Velocity;
namespace {

void BM_GroupIteratePositionPlusVelocity(benchmark::State& state) {
  ecs::World world;
  world.group<Position, Velocity>();
  for (std::int64_t i = 0; i < state.range(0); ++i) {
    const ecs::Entity e = world.create();
    world.emplace<Position>(e, Position{{static_cast<float>(i), 0.0f}});
    world.emplace<Velocity>(e);
  }
  const float dt = 1.0f / 60.0f;
  for (auto _ : state) {
    world.group<Position, const Velocity>().each([dt](Position& p, const Velocity& v) { p.value += v.value * dt; });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_GroupIteratePositionPlusVelocity)->Arg(1 << 20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench
