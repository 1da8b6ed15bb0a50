#include "systems/structuring/branch_joining.hpp"

#include <gtest/gtest.h>

#include "systems/contour/contour_extraction.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::contour {
namespace {

// A straight drag out of the shape, the way it changes least: one edge.
BranchGesture drag_out(const Skeleton& s, glm::vec2 from, float length) {
  BranchGesture g = begin_branch(SkeletonField(s), from);
  EXPECT_FALSE(follow_tool(g, from + g.direction * length));
  return g;
}

// What the user sees when the stroke ends: the skeleton with the branch.
std::vector<ContourLoop> live_contour(const Skeleton& s, const BranchGesture& g) {
  Skeleton with_branch = s;
  append_branch(g, with_branch, 0);
  float spacing = 0.0f;
  return extract_contour(SkeletonField(with_branch), spacing);
}

BranchAnchor join(Skeleton& s, const BranchGesture& g) { return join_branch(s, g, live_contour(s, g)); }

TEST(BranchJoining, AStrokeFromNearTheSkeletonTakesTheAnchorsRank) {
  Skeleton s = initial_skeleton();
  s.edges[0].rank = 3;
  const BranchGesture g = drag_out(s, {501, 345}, 150);  // next to the oval's left node
  const std::uint32_t revision = s.revision;
  const BranchAnchor anchor = join(s, g);
  EXPECT_FALSE(anchor.splits_edge) << "a link to the node changes the contour as little as a split would";
  EXPECT_EQ(anchor.node, 0u);
  EXPECT_EQ(s.revision, revision + 1);
  ASSERT_EQ(s.edges.size(), 3u) << "the oval's edge, the branch's edge and the link";
  EXPECT_EQ(s.edges[1].rank, 3);
  EXPECT_EQ(s.edges[2].rank, 3);
  EXPECT_EQ(s.edges[2].a, anchor.node);
  EXPECT_EQ(s.edges[2].b, 2u) << "linked to the branch's first vertex";
}

TEST(BranchJoining, AStrokeFromTheMiddleSplitsTheEdgeRatherThanSwellTheOval) {
  Skeleton s = initial_skeleton();
  const BranchGesture g = drag_out(s, {640, 350}, 150);
  const std::vector<ContourLoop> contour = live_contour(s, g);
  Skeleton with_branch = s;
  append_branch(g, with_branch, 0);
  // A link to either end node would run along the oval's own edge and add its field there.
  EXPECT_GT(visible_change(SkeletonField(with_branch), contour, g.anchored[0], nearest_node(s, {640, 350})), 10.0f);
  const BranchAnchor anchor = join_branch(s, g, contour);
  EXPECT_EQ(anchor.kind, AnchorKind::gradient);
  EXPECT_TRUE(anchor.splits_edge);
  EXPECT_LT(anchor.visible_change, 5.0f);
  EXPECT_NEAR(anchor.position.x, 640.0f, 1.0f);
  ASSERT_EQ(s.edges.size(), 4u) << "two halves of the oval's edge, the branch and the link";
}

TEST(BranchJoining, AStrokeFromNearTheContourIsADetail) {
  Skeleton s = initial_skeleton();
  s.edges[0].rank = 3;
  const BranchGesture g = drag_out(s, {640, 280}, 60);  // 10 px inside the top of the oval
  ASSERT_LT(g.anchored[0].weight, 15.0f);
  join(s, g);
  EXPECT_EQ(s.edges.back().rank, 2) << "one rank below the oval's";
  EXPECT_EQ(largest_rank_at(s, 0), 3);
}

TEST(BranchJoining, ALinkThatWouldLeaveTheShapeSplitsTheStrongestEdgeInstead) {
  Skeleton s;
  s.nodes = {{{100, 300}, 30}, {{900, 300}, 30}, {{500, 100}, 30}};
  s.edges = {{0, 1, 0}, {1, 2, 0}};  // the nearest node to (500, 300) is (500, 100), across empty space
  const BranchGesture g = drag_out(s, {500, 310}, 100);
  const BranchAnchor anchor = join(s, g);
  EXPECT_TRUE(anchor.splits_edge);
  EXPECT_EQ(anchor.edge, 0u);
  EXPECT_NEAR(anchor.position.x, 500.0f, 0.5f);
  EXPECT_NEAR(anchor.position.y, 300.0f, 0.5f);
  ASSERT_EQ(s.edges.size(), 5u) << "two halves of the split edge, the other edge, the branch and the link";
  EXPECT_EQ(s.edges[0].b, anchor.node);
  EXPECT_EQ(s.edges[2].a, anchor.node);
}

TEST(BranchJoining, TheUnionAnchorIsTheNodeWhoseDiscHoldsThePointDeepest) {
  Skeleton s;
  s.nodes = {{{300, 300}, 130}, {{480, 300}, 15}};
  s.edges = {{0, 1, 0}};
  EXPECT_EQ(nearest_node(s, {440, 330}).node, 1u);
  EXPECT_EQ(union_node(s, {440, 330}).node, 0u) << "141 - 130 = 11 px deep against 50 - 15 = 35";
  EXPECT_EQ(union_node(s, {440, 330}).kind, AnchorKind::disc_union);
}

TEST(BranchJoining, TheChosenAnchorMovesTheContourLeast) {
  for (const glm::vec2 start : {glm::vec2(640, 350), glm::vec2(700, 300), glm::vec2(520, 330), glm::vec2(760, 380)}) {
    Skeleton s = initial_skeleton();
    const BranchGesture g = drag_out(s, start, 120);
    const std::vector<ContourLoop> contour = live_contour(s, g);
    Skeleton with_branch = s;
    append_branch(g, with_branch, 0);
    const SkeletonField shape(with_branch);
    const SkeletonNode b0 = g.anchored.front();
    const BranchAnchor chosen = choose_anchor(s, shape, contour, b0);
    for (const BranchAnchor& other : {strongest_point(s, b0.position), nearest_node(s, b0.position), union_node(s, b0.position)}) {
      const float cost = visible_change(shape, contour, b0, other) + (other.splits_edge ? split_penalty : 0.0f);
      const float chosen_cost = chosen.visible_change + (chosen.splits_edge ? split_penalty : 0.0f);
      EXPECT_LE(chosen_cost, cost + 1e-4f) << "start " << start.x << "," << start.y;
    }
  }
}

}  // namespace
}  // namespace sks::contour
