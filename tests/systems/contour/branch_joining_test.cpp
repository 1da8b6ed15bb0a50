#include "systems/contour/branch_joining.hpp"

#include <gtest/gtest.h>

#include "systems/contour/initial_shape.hpp"

namespace sks::contour {
namespace {

// A straight drag out of the shape, the way it changes least: one edge.
BranchGesture drag_out(const Skeleton& s, glm::vec2 from, float length) {
  BranchGesture g = begin_branch(SkeletonField(s), from);
  EXPECT_FALSE(follow_tool(g, from + g.direction * length));
  return g;
}

TEST(BranchJoining, AStrokeFromNearTheSkeletonTakesTheAnchorsRank) {
  Skeleton s = initial_skeleton();
  s.edges[0].rank = 3;
  const BranchGesture g = drag_out(s, {640, 350}, 150);
  const std::uint32_t revision = s.revision;
  const BranchAnchor anchor = join_branch(s, g);
  EXPECT_FALSE(anchor.splits_edge) << "the nearest node is reachable inside the shape";
  EXPECT_EQ(s.revision, revision + 1);
  ASSERT_EQ(s.edges.size(), 3u) << "the oval's edge, the branch's edge and the link";
  EXPECT_EQ(s.edges[1].rank, 3);
  EXPECT_EQ(s.edges[2].rank, 3);
  EXPECT_EQ(s.edges[2].a, anchor.node);
  EXPECT_EQ(s.edges[2].b, 2u) << "linked to the branch's first vertex";
}

TEST(BranchJoining, AStrokeFromNearTheContourIsADetail) {
  Skeleton s = initial_skeleton();
  s.edges[0].rank = 3;
  const BranchGesture g = drag_out(s, {640, 280}, 60);  // 10 px inside the top of the oval
  ASSERT_LT(g.anchored[0].weight, 15.0f);
  join_branch(s, g);
  EXPECT_EQ(s.edges.back().rank, 2) << "one rank below the oval's";
  EXPECT_EQ(largest_rank_at(s, 0), 3);
}

TEST(BranchJoining, ALinkThatWouldLeaveTheShapeSplitsTheStrongestEdgeInstead) {
  Skeleton s;
  s.nodes = {{{100, 300}, 30}, {{900, 300}, 30}, {{500, 100}, 30}};
  s.edges = {{0, 1, 0}, {1, 2, 0}};  // the nearest node to (500, 300) is (500, 100), across empty space
  const BranchGesture g = drag_out(s, {500, 310}, 100);
  const BranchAnchor anchor = join_branch(s, g);
  EXPECT_TRUE(anchor.splits_edge);
  EXPECT_EQ(anchor.edge, 0u);
  EXPECT_NEAR(anchor.position.x, 500.0f, 0.5f);
  EXPECT_NEAR(anchor.position.y, 300.0f, 0.5f);
  ASSERT_EQ(s.edges.size(), 5u) << "two halves of the split edge, the other edge, the branch and the link";
  EXPECT_EQ(s.edges[0].b, anchor.node);
  EXPECT_EQ(s.edges[2].a, anchor.node);
}

}  // namespace
}  // namespace sks::contour
