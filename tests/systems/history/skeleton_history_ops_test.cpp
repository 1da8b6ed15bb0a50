#include "systems/history/skeleton_history_ops.hpp"

#include <gtest/gtest.h>

#include "components/skeleton_history.hpp"

namespace sks::systems {
namespace {

Skeleton with_nodes(std::size_t n) {
  Skeleton s;
  for (std::size_t i = 0; i < n; ++i) s.nodes.push_back({{static_cast<float>(10 * i), 0.0f}, 20.0f});
  return s;
}

// Two operations: one node, then two, then three.
ecs::World two_operations() {
  ecs::World world;
  world.singleton<Skeleton>() = with_nodes(1);
  record_studio_operation(world, world.singleton<Skeleton>());
  world.singleton<Skeleton>() = with_nodes(2);
  record_studio_operation(world, world.singleton<Skeleton>());
  world.singleton<Skeleton>() = with_nodes(3);
  return world;
}

TEST(SkeletonHistoryOps, UndoGoesBackAWholeOperationAndRedoForward) {
  ecs::World world = two_operations();
  ASSERT_TRUE(undo_studio_operation(world));
  EXPECT_EQ(world.read_singleton<Skeleton>()->nodes.size(), 2u);
  ASSERT_TRUE(undo_studio_operation(world));
  EXPECT_EQ(world.read_singleton<Skeleton>()->nodes.size(), 1u);
  EXPECT_FALSE(undo_studio_operation(world)) << "nothing before the first operation";
  ASSERT_TRUE(redo_studio_operation(world));
  ASSERT_TRUE(redo_studio_operation(world));
  EXPECT_EQ(world.read_singleton<Skeleton>()->nodes.size(), 3u);
  EXPECT_FALSE(redo_studio_operation(world));
}

TEST(SkeletonHistoryOps, EveryStepIsANewRevisionSoTheContourFollows) {
  ecs::World world = two_operations();
  const std::uint32_t before = world.read_singleton<Skeleton>()->revision;
  undo_studio_operation(world);
  const std::uint32_t undone = world.read_singleton<Skeleton>()->revision;
  redo_studio_operation(world);
  EXPECT_GT(undone, before);
  EXPECT_GT(world.read_singleton<Skeleton>()->revision, undone);
}

TEST(SkeletonHistoryOps, AnOperationAfterUndoForgetsTheRedo) {
  ecs::World world = two_operations();
  undo_studio_operation(world);
  record_studio_operation(world, world.singleton<Skeleton>());
  world.singleton<Skeleton>() = with_nodes(5);
  EXPECT_FALSE(redo_studio_operation(world));
  ASSERT_TRUE(undo_studio_operation(world));
  EXPECT_EQ(world.read_singleton<Skeleton>()->nodes.size(), 2u);
}

TEST(SkeletonHistoryOps, TheHistoryIsBounded) {
  ecs::World world;
  world.singleton<Skeleton>() = with_nodes(1);
  for (std::size_t i = 0; i < max_undo_operations + 5; ++i) record_studio_operation(world, world.singleton<Skeleton>());
  EXPECT_EQ(world.read_singleton<SkeletonHistory>()->skeletons.size(), max_undo_operations);
}

}  // namespace
}  // namespace sks::systems
