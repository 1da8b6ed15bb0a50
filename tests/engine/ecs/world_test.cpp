#include "engine/ecs/world.hpp"

#include "engine/ecs/snapshot.hpp"

#include <gtest/gtest.h>

#include "tests/engine/ecs/test_components.hpp"

namespace sks::ecs {
namespace {

using test::Label;
using test::Position;
using test::Velocity;

TEST(World, CreatedEntitiesAreAliveAndDistinct) {
  World w;
  const Entity a = w.create();
  const Entity b = w.create();
  EXPECT_TRUE(w.alive(a));
  EXPECT_TRUE(w.alive(b));
  EXPECT_NE(a, b);
  EXPECT_EQ(w.alive_count(), 2u);
}

TEST(World, StaleHandleIsDetectedAndNeverAliasesTheReusedIndex) {
  World w;
  const Entity old = w.create();
  w.emplace<Position>(old, Position{{1.0f, 2.0f}});
  w.destroy(old);
  const Entity reused = w.create();
  ASSERT_EQ(reused.index, old.index) << "the free list reuses the index";
  EXPECT_NE(reused.generation, old.generation);
  EXPECT_FALSE(w.alive(old));
  EXPECT_TRUE(w.alive(reused));
  w.emplace<Position>(reused, Position{{5.0f, 6.0f}});
  EXPECT_FALSE(w.has<Position>(old));
  EXPECT_EQ(w.find<Position>(old), nullptr);
  EXPECT_THROW(w.get<Position>(old), std::logic_error);
  EXPECT_THROW(w.emplace<Velocity>(old), std::logic_error);
  EXPECT_EQ(w.get<Position>(reused).value.x, 5.0f);
}

TEST(World, DestroyRemovesEveryComponent) {
  World w;
  const Entity e = w.create();
  w.emplace<Position>(e);
  w.emplace<Velocity>(e);
  w.destroy(e);
  EXPECT_EQ(w.pool<Position>().size(), 0u);
  EXPECT_EQ(w.pool<Velocity>().size(), 0u);
  w.destroy(e);  // destroying a stale handle does nothing
  EXPECT_EQ(w.alive_count(), 0u);
}

// Destroy visits the pools there are, whenever they were made: before the entity, after it, or
// by a restore.
TEST(World, DestroyReachesPoolsMadeLaterAndByARestore) {
  World w;
  const Entity e = w.create();
  w.emplace<Position>(e);
  w.emplace<Label>(e);  // a pool made after the first
  const WorldSnapshot saved = w.snapshot();
  w.destroy(e);
  EXPECT_TRUE(w.pool<Position>().empty());
  EXPECT_TRUE(w.pool<Label>().empty());

  World other;
  other.restore(saved);  // its pools are made by the restore
  ASSERT_TRUE(other.has<Label>(e));
  other.destroy(e);
  EXPECT_FALSE(other.alive(e));
  EXPECT_TRUE(other.pool<Position>().empty());
  EXPECT_TRUE(other.pool<Label>().empty());
}

TEST(World, AddGetHasRemove) {
  World w;
  const Entity e = w.create();
  EXPECT_FALSE(w.has<Label>(e));
  w.emplace<Label>(e, Label{"tree", {1, 2}});
  EXPECT_TRUE(w.has<Label>(e));
  EXPECT_EQ(w.read<Label>(e).text, "tree");
  EXPECT_THROW(w.emplace<Label>(e), std::logic_error) << "a second Label on one entity";
  w.remove<Label>(e);
  EXPECT_FALSE(w.has<Label>(e));
  EXPECT_TRUE(w.alive(e));
  EXPECT_THROW(w.read<Label>(e), std::logic_error);
}

TEST(World, RemovalKeepsOtherEntitiesValues) {
  World w;
  std::vector<Entity> es;
  for (int i = 0; i < 5; ++i) {
    es.push_back(w.create());
    w.emplace<Position>(es.back(), Position{{static_cast<float>(i), 0.0f}});
  }
  w.remove<Position>(es[1]);
  w.remove<Position>(es[4]);
  EXPECT_EQ(w.read<Position>(es[0]).value.x, 0.0f);
  EXPECT_EQ(w.read<Position>(es[2]).value.x, 2.0f);
  EXPECT_EQ(w.read<Position>(es[3]).value.x, 3.0f);
  EXPECT_EQ(w.pool<Position>().size(), 3u);
}

TEST(World, TwoTypesWithOneIdAreRefused) {
  World w;
  w.register_component<Position>();
  EXPECT_THROW(w.register_component<test::PositionImpostor>(), std::logic_error);
}

TEST(World, SingletonIsCreatedOnceAndReadable) {
  World w;
  EXPECT_EQ(w.read_singleton<Label>(), nullptr);
  w.singleton<Label>().text = "global";
  w.singleton<Label>().numbers.push_back(3);
  ASSERT_NE(w.read_singleton<Label>(), nullptr);
  EXPECT_EQ(w.read_singleton<Label>()->text, "global");
  EXPECT_EQ(w.read_singleton<Label>()->numbers.size(), 1u);
  EXPECT_EQ(w.pool<Label>().size(), 1u);
}

TEST(World, FreeListOrderIsLastInFirstOut) {
  World w;
  const Entity a = w.create();
  const Entity b = w.create();
  const Entity c = w.create();
  w.destroy(a);
  w.destroy(c);
  EXPECT_EQ(w.create().index, c.index);
  EXPECT_EQ(w.create().index, a.index);
  EXPECT_EQ(w.create().index, 3u);
  (void)b;
}

TEST(WorldHash, IncrementalEqualsFullAfterMutations) {
  World w;
  std::vector<Entity> es;
  for (int i = 0; i < 50; ++i) {
    es.push_back(w.create());
    w.emplace<Position>(es.back(), Position{{static_cast<float>(i), 1.0f}});
    if (i % 3 == 0) w.emplace<Label>(es.back(), Label{std::to_string(i), {i}});
  }
  EXPECT_EQ(w.state_hash().combined, w.state_hash(HashMode::full).combined);
  w.get<Position>(es[7]).value.x = 99.0f;
  w.get<Label>(es[9]).numbers.push_back(4);
  w.destroy(es[20]);
  w.remove<Position>(es[30]);
  const std::uint64_t incremental = w.state_hash().combined;
  EXPECT_EQ(incremental, w.state_hash(HashMode::full).combined);
}

TEST(WorldHash, AnyFieldChangeChangesTheHashAndNamesItsPart) {
  World w;
  const Entity e = w.create();
  w.emplace<Position>(e, Position{{1.0f, 2.0f}});
  w.emplace<Velocity>(e, Velocity{{3.0f, 4.0f}});
  const StateHash before = w.state_hash();
  w.get<Velocity>(e).value.y = 4.5f;
  const StateHash after = w.state_hash();
  EXPECT_NE(before.combined, after.combined);
  ASSERT_EQ(before.parts.size(), after.parts.size());
  for (std::size_t i = 0; i < before.parts.size(); ++i) {
    const bool is_velocity = before.parts[i].id == Velocity::component_id;
    EXPECT_EQ(before.parts[i].hash != after.parts[i].hash, is_velocity) << w.component_name(before.parts[i].id);
  }
}

TEST(WorldHash, PrngAndTickArePartOfTheState) {
  World a;
  World b;
  EXPECT_EQ(a.state_hash().combined, b.state_hash().combined);
  b.prng().next_u32();
  EXPECT_NE(a.state_hash().combined, b.state_hash().combined);
  a.prng().next_u32();
  EXPECT_EQ(a.state_hash().combined, b.state_hash().combined);
  a.set_tick(5);
  EXPECT_NE(a.state_hash().combined, b.state_hash().combined);
}

TEST(WorldHash, SameContentsInAnotherWorldHashEqually) {
  auto build = [](World& w) {
    for (int i = 0; i < 10; ++i) {
      const Entity e = w.create();
      w.emplace<Label>(e, Label{"n" + std::to_string(i), {i, i * i}});
    }
  };
  World a;
  World b;
  build(a);
  build(b);
  EXPECT_EQ(a.state_hash().combined, b.state_hash().combined);
}

}  // namespace
}  // namespace sks::ecs
