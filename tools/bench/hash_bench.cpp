#include <benchmark/benchmark.h>

#include "engine/ecs/world.hpp"
#include "tests/engine/ecs/test_components.hpp"

namespace sks::bench {

using test::Position;
using test::Velocity;
namespace {

void fill(ecs::World& world, std::int64_t count) {
  for (std::int64_t i = 0; i < count; ++i) {
    const ecs::Entity e = world.create();
    world.emplace<Position>(e, Position{{static_cast<float>(i), 0.0f}});
    world.emplace<Velocity>(e);
  }
}

// Every value rehashed: the cost of a first hash, or of verifying with HashMode::full.
void BM_HashWorldFull(benchmark::State& state) {
  ecs::World world;
  fill(world, state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(world.state_hash(ecs::HashMode::full).combined);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_HashWorldFull)->Arg(100000)->Unit(benchmark::kMicrosecond);

// Nothing changed since the last hash: only the cached value hashes are combined.
void BM_HashWorldUnchanged(benchmark::State& state) {
  ecs::World world;
  fill(world, state.range(0));
  world.state_hash();
  for (auto _ : state) benchmark::DoNotOptimize(world.state_hash().combined);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_HashWorldUnchanged)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sks::bench
