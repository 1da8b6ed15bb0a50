#include "systems/contour/dirty_region.hpp"
#include "systems/contour/skeleton_field.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "systems/contour/scalis_edge.hpp"
#include "tests/support/random_skeleton.hpp"

namespace sks::contour {
namespace {

AxisBox support_of(const Skeleton& s, const SkeletonEdge& e) {
  const SkeletonNode& a = s.nodes[e.a];
  const SkeletonNode& b = s.nodes[e.b];
  return support_box({glm::dvec2(a.position), glm::dvec2(b.position), a.weight, b.weight});
}

bool covered(const std::vector<AxisBox>& region, glm::dvec2 p) {
  return std::any_of(region.begin(), region.end(), [&](const AxisBox& b) { return b.contains(p); });
}

TEST(DirtyRegion, IdenticalSkeletonsHaveNone) {
  const Skeleton s = test::random_tree_skeleton(100);
  EXPECT_TRUE(dirty_region(s, s).empty());
}

TEST(DirtyRegion, AnAddedEdgeIsDirtyOverItsSupportAndNothingElse) {
  const Skeleton before = test::random_tree_skeleton(100);
  Skeleton after = before;
  const SkeletonNode from = after.nodes[40];
  after.nodes.push_back({from.position + glm::vec2(7.0f, 5.0f), 0.9f * from.weight});
  after.edges.push_back({40, static_cast<std::uint32_t>(after.nodes.size() - 1), 0});
  const std::vector<AxisBox> region = dirty_region(before, after);
  ASSERT_EQ(region.size(), 1u);
  const AxisBox support = support_of(after, after.edges.back());
  EXPECT_EQ(region[0].lo, support.lo);
  EXPECT_EQ(region[0].hi, support.hi);
}

TEST(DirtyRegion, AMovedEdgeIsDirtyWhereItWasAndWhereItIsAndNotFarAway) {
  const Skeleton before = test::random_tree_skeleton(100);
  Skeleton after = before;
  // The last node is a leaf: moving it moves exactly one edge.
  after.nodes.back().position += glm::vec2(3.0f, -2.0f);
  const SkeletonEdge& moved = before.edges.back();
  ASSERT_EQ(moved.b, before.nodes.size() - 1);
  const AxisBox old_support = support_of(before, moved);
  const AxisBox new_support = support_of(after, moved);
  const std::vector<AxisBox> region = dirty_region(before, after);
  for (const AxisBox& b : {old_support, new_support})
    for (const glm::dvec2 corner : {b.lo, b.hi, glm::dvec2(b.lo.x, b.hi.y), glm::dvec2(b.hi.x, b.lo.y)})
      EXPECT_TRUE(covered(region, corner)) << corner.x << "," << corner.y;
  const AxisBox both = old_support.united(new_support);
  for (const AxisBox& b : region) {
    EXPECT_GE(b.lo.x, both.lo.x);
    EXPECT_GE(b.lo.y, both.lo.y);
    EXPECT_LE(b.hi.x, both.hi.x);
    EXPECT_LE(b.hi.y, both.hi.y);
  }
  EXPECT_FALSE(covered(region, glm::dvec2(before.nodes[0].position))) << "the root is far from the moved leaf";
}

TEST(DirtyRegion, EdgesThatOnlyChangedPlaceInTheListAreNoChange) {
  const Skeleton before = test::random_tree_skeleton(100);
  Skeleton after = before;
  std::reverse(after.edges.begin(), after.edges.end());
  EXPECT_TRUE(dirty_region(before, after).empty());

  // Removing an edge from the middle shifts the rest, but only the removed one changed.
  Skeleton fewer = before;
  const SkeletonEdge removed = fewer.edges[50];
  fewer.edges.erase(fewer.edges.begin() + 50);
  const std::vector<AxisBox> region = dirty_region(before, fewer);
  ASSERT_EQ(region.size(), 1u);
  EXPECT_EQ(region[0].lo, support_of(before, removed).lo);
  EXPECT_EQ(region[0].hi, support_of(before, removed).hi);
}

TEST(DirtyRegion, SeparateChangesGiveSeparateBoxes) {
  Skeleton before;
  before.nodes = {{{100, 100}, 10}, {{130, 100}, 10}, {{900, 600}, 10}, {{930, 600}, 10}};
  before.edges = {{0, 1, 0}, {2, 3, 0}};
  Skeleton after = before;
  after.nodes[1].position.x += 4.0f;
  after.nodes[3].position.x += 4.0f;
  EXPECT_EQ(dirty_region(before, after).size(), 2u);
}

TEST(DirtyRegion, ManyChangesComeBackAsOneBoxAroundThemAll) {
  const Skeleton before = test::random_tree_skeleton(200);
  Skeleton after = before;
  for (SkeletonNode& n : after.nodes) n.position.x += 1.0f;
  const std::vector<AxisBox> region = dirty_region(before, after);
  ASSERT_EQ(region.size(), 1u);
  for (const SkeletonEdge& e : before.edges) {
    const AxisBox b = support_of(before, e);
    EXPECT_TRUE(region[0].contains(b.lo) && region[0].contains(b.hi));
  }
}

TEST(DirtyRegion, SourceEdgesSkipWhatTheFieldSkips) {
  Skeleton s;
  s.nodes = {{{0, 0}, 10}, {{100, 0}, 10}};
  s.edges = {{0, 1, 0}, {0, 7, 0}, {1, 1, 0}};
  const std::vector<ContourSourceEdge> edges = source_edges(s);
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].b.position.x, 100.0f);
}

}  // namespace
}  // namespace sks::contour
