#include "engine/ecs/group.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "engine/ecs/snapshot.hpp"
#include "tests/engine/ecs/test_components.hpp"

namespace sks::ecs {
namespace {

using test::Label;
using test::Position;
using test::Velocity;

std::set<Entity> grouped(World& w) {
  std::set<Entity> out;
  w.group<Position, const Velocity>().each([&](Entity e, Position&, const Velocity&) { out.insert(e); });
  return out;
}

std::set<Entity> viewed(World& w) {
  std::set<Entity> out;
  w.view<const Position, const Velocity>().each([&](Entity e, const Position&, const Velocity&) { out.insert(e); });
  return out;
}

std::size_t group_size(World& w) { return w.group<Position, Velocity>().size(); }

// The group's invariant, checked from the pools themselves.
void expect_packed_front(World& w) {
  const auto size = w.group<Position, Velocity>().size();
  const auto& p = w.pool<Position>().entities();
  const auto& v = w.pool<Velocity>().entities();
  for (std::size_t i = 0; i < size; ++i) ASSERT_EQ(p[i], v[i]) << "position " << i;
  for (std::size_t i = size; i < p.size(); ++i) ASSERT_FALSE(w.has<Velocity>(p[i]));
  for (std::size_t i = size; i < v.size(); ++i) ASSERT_FALSE(w.has<Position>(v[i]));
}

TEST(Group, SortsExistingEntitiesInAndFollowsEveryChange) {
  World w;
  std::vector<Entity> es;
  for (int i = 0; i < 200; ++i) {
    es.push_back(w.create());
    if (i % 2 == 0) w.emplace<Position>(es.back());
    if (i % 3 == 0) w.emplace<Velocity>(es.back());
  }
  EXPECT_EQ(group_size(w), 34u);
  expect_packed_front(w);
  Prng prng(5);
  for (int step = 0; step < 3000; ++step) {
    const Entity e = es[prng.next_below(static_cast<std::uint32_t>(es.size()))];
    switch (prng.next_below(5)) {
      case 0: if (w.alive(e) && !w.has<Position>(e)) w.emplace<Position>(e); break;
      case 1: if (w.alive(e) && !w.has<Velocity>(e)) w.emplace<Velocity>(e); break;
      case 2: w.remove<Position>(e); break;
      case 3: w.remove<Velocity>(e); break;
      default:
        w.destroy(e);
        es.push_back(w.create());
    }
    ASSERT_EQ(grouped(w), viewed(w)) << "step " << step;
  }
  expect_packed_front(w);
}

TEST(Group, ValuesTravelWithTheirEntities) {
  World w;
  w.group<Position, Velocity>();
  const Entity a = w.create();
  const Entity b = w.create();
  w.emplace<Position>(a, Position{{1.0f, 0.0f}});
  w.emplace<Position>(b, Position{{2.0f, 0.0f}});
  Velocity& bv = w.emplace<Velocity>(b, Velocity{{20.0f, 0.0f}});
  EXPECT_EQ(bv.value.x, 20.0f) << "emplace returns the value where it ended up";
  w.emplace<Velocity>(a, Velocity{{10.0f, 0.0f}});
  w.group<Position, const Velocity>().each([](Position& p, const Velocity& v) { p.value += v.value; });
  EXPECT_EQ(w.read<Position>(a).value.x, 11.0f);
  EXPECT_EQ(w.read<Position>(b).value.x, 22.0f);
  w.remove<Velocity>(b);
  EXPECT_EQ(group_size(w), 1u);
  EXPECT_EQ(w.read<Position>(b).value.x, 22.0f);
  EXPECT_EQ(w.read<Velocity>(a).value.x, 10.0f);
}

TEST(Group, APoolBelongsToOneGroup) {
  World w;
  w.group<Position, Velocity>();
  w.group<Velocity, Position>();  // the same group, asked for in another order
  EXPECT_THROW((w.group<Position, Label>()), std::logic_error);
}

TEST(Group, DestroyDuringIterationIsDeferred) {
  World w;
  for (int i = 0; i < 10; ++i) {
    const Entity e = w.create();
    w.emplace<Position>(e);
    w.emplace<Velocity>(e);
  }
  int visits = 0;
  w.group<Position, Velocity>().each([&](Entity e, Position&, Velocity&) {
    ++visits;
    if (visits % 2 == 0) w.destroy(e);
  });
  EXPECT_EQ(visits, 10);
  EXPECT_EQ(group_size(w), 5u);
  expect_packed_front(w);
}

TEST(Group, SnapshotsRestoreTheGroupWithThePools) {
  World w;
  w.group<Position, Velocity>();
  std::vector<Entity> es;
  for (int i = 0; i < 20; ++i) {
    es.push_back(w.create());
    w.emplace<Position>(es.back());
    if (i % 2 == 0) w.emplace<Velocity>(es.back());
  }
  const WorldSnapshot saved = w.snapshot();
  const std::uint64_t hash = w.state_hash(HashMode::full).combined;
  for (int i = 0; i < 20; i += 4) w.remove<Velocity>(es[i]);
  for (int i = 1; i < 20; i += 4) w.emplace<Velocity>(es[i]);
  w.restore(saved);
  EXPECT_EQ(w.state_hash(HashMode::full).combined, hash);
  EXPECT_EQ(group_size(w), 10u);
  expect_packed_front(w);
  EXPECT_EQ(grouped(w), viewed(w));

  World other;
  const WorldSnapshot before_group = other.snapshot();
  other.group<Position, Velocity>();
  EXPECT_THROW(other.restore(before_group), std::logic_error);
}

}  // namespace
}  // namespace sks::ecs
