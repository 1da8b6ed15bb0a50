#include "engine/ecs/view.hpp"

#include <gtest/gtest.h>

#include "engine/ecs/world.hpp"
#include "tests/engine/ecs/test_components.hpp"

namespace sks::ecs {
namespace {

using test::Label;
using test::Position;
using test::Velocity;

TEST(View, VisitsExactlyTheEntitiesWithEveryComponent) {
  World w;
  std::vector<Entity> both;
  for (int i = 0; i < 20; ++i) {
    const Entity e = w.create();
    w.emplace<Position>(e, Position{{static_cast<float>(i), 0.0f}});
    if (i % 4 == 0) {
      w.emplace<Velocity>(e, Velocity{{1.0f, 0.0f}});
      both.push_back(e);
    }
  }
  std::vector<Entity> seen;
  w.view<Position, const Velocity>().each([&](Entity e, Position& p, const Velocity& v) {
    p.value += v.value;
    seen.push_back(e);
  });
  EXPECT_EQ(seen, both) << "walks the smaller Velocity pool in its dense order";
  EXPECT_EQ(w.read<Position>(both[1]).value.x, 5.0f);
  EXPECT_EQ(w.read<Position>(w.pool<Position>().entities()[1]).value.x, 1.0f);
}

TEST(View, CallableWithoutEntityArgument) {
  World w;
  for (int i = 0; i < 3; ++i) w.emplace<Position>(w.create());
  int count = 0;
  w.view<const Position>().each([&](const Position&) { ++count; });
  EXPECT_EQ(count, 3);
}

TEST(View, DestroyDuringIterationIsDeferredUntilTheEnd) {
  World w;
  for (int i = 0; i < 10; ++i) w.emplace<Position>(w.create(), Position{{static_cast<float>(i), 0.0f}});
  int visited = 0;
  w.view<Position>().each([&](Entity e, Position&) {
    ++visited;
    w.destroy(e);
    EXPECT_TRUE(w.alive(e)) << "still alive until the iteration ends";
  });
  EXPECT_EQ(visited, 10);
  EXPECT_EQ(w.alive_count(), 0u);
  EXPECT_EQ(w.pool<Position>().size(), 0u);
}

TEST(View, RemoveAndDeferredWorkWaitForTheOutermostIteration) {
  World w;
  for (int i = 0; i < 4; ++i) {
    const Entity e = w.create();
    w.emplace<Position>(e);
    w.emplace<Velocity>(e);
  }
  int inner_visits = 0;
  bool deferred_ran = false;
  w.view<Position>().each([&](Entity e, Position&) {
    w.remove<Velocity>(e);
    w.view<const Velocity>().each([&](const Velocity&) { ++inner_visits; });
    w.defer([&](World&) { deferred_ran = true; });
    EXPECT_FALSE(deferred_ran);
  });
  EXPECT_EQ(inner_visits, 16) << "nested views still see every Velocity";
  EXPECT_TRUE(deferred_ran);
  EXPECT_EQ(w.pool<Velocity>().size(), 0u);
}

TEST(View, AddingToAPoolBeingIteratedIsRefusedWithAMessage) {
  World w;
  w.emplace<Position>(w.create());
  try {
    w.view<Position>().each([&](Position&) { w.emplace<Position>(w.create()); });
    FAIL() << "expected a logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("Position"), std::string::npos);
  }
  EXPECT_FALSE(w.iterating()) << "the guard unwinds on exceptions";
  w.emplace<Position>(w.create());  // allowed again once the iteration is over
}

TEST(View, AddingToAnotherPoolDuringIterationWorks) {
  World w;
  for (int i = 0; i < 3; ++i) w.emplace<Position>(w.create());
  w.view<const Position>().each([&](Entity e, const Position&) { w.emplace<Label>(e, Label{"x", {}}); });
  EXPECT_EQ(w.pool<Label>().size(), 3u);
}

TEST(View, ReadOnlyAccessKeepsCachedHashesValid) {
  World w;
  for (int i = 0; i < 8; ++i) w.emplace<Position>(w.create(), Position{{static_cast<float>(i), 0.0f}});
  const std::uint64_t before = w.state_hash().combined;
  w.view<const Position>().each([](const Position&) {});
  EXPECT_EQ(w.state_hash().combined, before);
  w.view<Position>().each([](Position& p) { p.value.y += 1.0f; });
  const std::uint64_t after = w.state_hash().combined;
  EXPECT_NE(after, before);
  EXPECT_EQ(after, w.state_hash(HashMode::full).combined);
}

}  // namespace
}  // namespace sks::ecs
