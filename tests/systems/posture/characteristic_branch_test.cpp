#include "systems/posture/characteristic_branch.hpp"

#include <gtest/gtest.h>

namespace sks::posture {
namespace {

// A body (rank 0, two edges meeting at 1) with a neck and head (rank -1, two edges from 1) and an
// ear on the head (rank -2).
Skeleton animal() {
  Skeleton s;
  s.nodes = {{{400, 400}, 60}, {{700, 400}, 60}, {{800, 300}, 25}, {{880, 230}, 22}, {{900, 180}, 8}, {{900, 420}, 50}};
  s.edges = {{0, 1, 0}, {1, 2, -1}, {2, 3, -1}, {3, 4, -2}, {1, 5, 0}};
  return s;
}

TEST(CharacteristicBranch, GrabbingTheHeadPicksTheNecksLevelNotTheBody) {
  const Skeleton s = animal();
  // Beside the head node (880, 230), on the side away from the ear.
  const CharacteristicBranch b = characteristic_branch(s, {900, 250});
  EXPECT_EQ(b.rank, -1);
  ASSERT_EQ(b.nodes.size(), 3u);
  EXPECT_EQ(b.nodes.front(), 3u) << "the head: the free end at rank -1";
  EXPECT_EQ(b.nodes[1], 2u);
  EXPECT_EQ(b.nodes.back(), 1u) << "the tail: where the neck meets the body";
}

TEST(CharacteristicBranch, GrabbingTheBodyPicksTheBody) {
  const Skeleton s = animal();
  const CharacteristicBranch b = characteristic_branch(s, {550, 460});
  EXPECT_EQ(b.rank, 0);
  EXPECT_EQ(b.grabbed_edge, 0u);
  EXPECT_EQ(b.nodes, (std::vector<std::uint32_t>{0, 1, 5})) << "through the junction: the neck's rank is below the body's";
}

TEST(CharacteristicBranch, GrabbingMidNeckCutsTheBranchThereSoTheHeadFollowsRigidly) {
  const Skeleton s = animal();
  const CharacteristicBranch b = characteristic_branch(s, {739, 339});  // beside the lower neck edge
  EXPECT_EQ(b.rank, -1);
  ASSERT_EQ(b.nodes.size(), 2u);
  EXPECT_EQ(b.nodes.front(), 2u) << "b_0 is the grabbed edge's head-side end";
  EXPECT_EQ(b.nodes.back(), 1u);
}

TEST(CharacteristicBranch, OnTheOvalTheGrabbedEndMoves) {
  Skeleton s;
  s.nodes = {{{500, 360}, 90}, {{780, 360}, 90}};
  s.edges = {{0, 1, 0}};
  EXPECT_EQ(characteristic_branch(s, {860, 360}).nodes.front(), 1u);
  EXPECT_EQ(characteristic_branch(s, {420, 360}).nodes.front(), 0u);
  EXPECT_TRUE(characteristic_branch(Skeleton{}, {0, 0}).nodes.empty());
}

}  // namespace
}  // namespace sks::posture
