#include "systems/structuring/structuring.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "systems/contour/contour_extraction.hpp"
#include "systems/structuring/egg_guide.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::contour {
namespace {

TEST(Structuring, TheDimensionAtAPointIsTheShapesRadiusThere) {
  Skeleton bar;
  bar.nodes = {{{100, 300}, 40}, {{900, 300}, 40}};
  bar.edges = {{0, 1, 0}};
  const SkeletonField field(bar);
  EXPECT_NEAR(dimension_at(field, {500, 300}), 40.0, 0.4) << "on the axis: the weight";
  EXPECT_NEAR(dimension_at(field, {500, 290}), 30.0, 0.4) << "10 px off the axis";
  EXPECT_NEAR(dimension_at(field, {500, 350}), 10.0, 0.4) << "outside, walking in";
  EXPECT_EQ(dimension_at(field, {500, 600}), 0.0) << "beyond the shape's reach";
  const SkeletonField oval(initial_skeleton());
  EXPECT_NEAR(dimension_at(oval, {640, 360}), initial_weight, 0.02 * initial_weight);
}

TEST(Structuring, NextToTheContourTheDimensionIsTheSmallGapEvenAtAPinchedFreeEnd) {
  // A thin branch's tip is pinched (radius 0.59 w at the end node): a long first step along the
  // curving gradient used to land on a far part of the iso-line.
  Skeleton s = initial_skeleton();
  s.nodes.push_back({{640, 150}, 20});
  s.edges.push_back({1, 2, 0});
  const SkeletonField field(s);
  float spacing = 0.0f;
  for (const ContourLoop& loop : extract_contour(field, spacing))
    for (std::size_t i = 0; i < loop.points.size(); i += 7) {
      const glm::dvec2 p(loop.points[i]);
      const FieldSample at = field.sample(p);
      const glm::dvec2 outward = -at.gradient / glm::length(at.gradient);
      EXPECT_NEAR(dimension_at(field, p + 1.5 * outward), 1.5, 0.3) << p.x << "," << p.y;
    }
}

TEST(Structuring, TheHalfLineDistanceIsPerpendicularAheadAndRadialBehind) {
  EXPECT_FLOAT_EQ(distance_to_half_line({5, 3}, {0, 0}, {1, 0}), 3.0f);
  EXPECT_FLOAT_EQ(distance_to_half_line({-4, 3}, {0, 0}, {1, 0}), 5.0f);
}

TEST(Structuring, AStrokeStartsWithTheDimensionAndPointsWhereTheShapeChangesLeast) {
  const SkeletonField oval(initial_skeleton());
  const BranchGesture g = begin_branch(oval, {640, 320});  // above the axis
  ASSERT_EQ(g.anchored.size(), 1u);
  EXPECT_NEAR(g.anchored[0].weight, initial_weight - 40.0f, 1.0f);
  EXPECT_FLOAT_EQ(g.tip.weight, g.anchored[0].weight * branch_weight_decay);
  EXPECT_NEAR(g.direction.x, 0.0f, 1e-3f);
  EXPECT_NEAR(g.direction.y, -1.0f, 1e-3f) << "straight up, out of the shape";
}

TEST(Structuring, AStraightGestureMakesOneEdge) {
  const SkeletonField oval(initial_skeleton());
  BranchGesture g = begin_branch(oval, {640, 320});
  for (int i = 1; i <= 200; ++i) EXPECT_FALSE(follow_tool(g, {640.0f + 0.1f * static_cast<float>(i), 320.0f - static_cast<float>(i)}));
  EXPECT_EQ(g.anchored.size(), 1u);
  // The tool ends at (660, 120), 5.7 degrees off d: the egg guide holds the tip a little short of
  // it on the same ray.
  const glm::vec2 tool = glm::vec2(660, 120) - g.anchored[0].position;
  const glm::vec2 tip = g.tip.position - g.anchored[0].position;
  EXPECT_NEAR(tip.x * tool.y - tip.y * tool.x, 0.0f, 0.05f);
  EXPECT_GT(glm::length(tip), 0.95f * glm::length(tool));
  EXPECT_LT(glm::length(tip), glm::length(tool));
}

TEST(Structuring, TurningAnchorsVerticesByTheHalfLineRuleWithDecayingWeights) {
  const Skeleton base = initial_skeleton();
  const SkeletonField oval(base);
  BranchGesture g = begin_branch(oval, {640, 320});
  const float w0 = g.anchored[0].weight;
  // Up 150 px, then right: the tip is anchored as soon as it is farther than w0 from the
  // upward half-line, and the egg guide holds the tip back from the tool.
  for (int i = 1; i <= 150; ++i) follow_tool(g, {640, 320.0f - static_cast<float>(i)});
  ASSERT_EQ(g.anchored.size(), 1u);
  int anchored_at = -1;
  for (int i = 1; i <= 300 && anchored_at < 0; ++i) {
    if (follow_tool(g, {640.0f + static_cast<float>(i), 170})) {
      anchored_at = i;
      g.direction = next_direction(base, g);
    }
  }
  ASSERT_GT(anchored_at, 0);
  int guided_beyond_w0 = 1;
  const glm::vec2 b0 = g.anchored[0].position;
  while (guided_tip(b0, {0, -1}, {640.0f + static_cast<float>(guided_beyond_w0), 170}).x - 640.0f <= w0) ++guided_beyond_w0;
  EXPECT_EQ(anchored_at, guided_beyond_w0) << "the first tool position whose guided tip is farther than w0 from the line";
  EXPECT_GT(anchored_at, static_cast<int>(std::floor(w0)) + 1) << "the shape resists sideways motion";
  ASSERT_EQ(g.anchored.size(), 2u);
  EXPECT_FLOAT_EQ(g.anchored[1].weight, w0 * branch_weight_decay);
  EXPECT_FLOAT_EQ(g.tip.weight, w0 * branch_weight_decay * branch_weight_decay);
  const glm::vec2 chain = glm::normalize(g.anchored[1].position - g.anchored[0].position);
  EXPECT_GT(glm::dot(g.direction, chain), 0.9f) << "the new direction carries the chain on";
  // Keep turning (down now): every new vertex weighs 0.9 of the one before.
  for (int i = 1; i <= 400; ++i)
    if (follow_tool(g, {640.0f + static_cast<float>(anchored_at), 170.0f + static_cast<float>(i)}))
      g.direction = next_direction(base, g);
  ASSERT_GE(g.anchored.size(), 3u);
  for (std::size_t i = 1; i < g.anchored.size(); ++i)
    EXPECT_FLOAT_EQ(g.anchored[i].weight, g.anchored[i - 1].weight * branch_weight_decay);
}

TEST(Structuring, AWindingBranchTapersToTheLeastWeightAndNoThinner) {
  const Skeleton base = initial_skeleton();
  BranchGesture g = begin_branch(SkeletonField(base), {640, 290});  // 20 px below the top
  // A zigzag: every turn anchors a vertex, 0.9 of the one before, until the least weight.
  for (int i = 1; i <= 2000; ++i) {
    const float x = 640.0f + ((i / 40) % 2 == 0 ? 1.0f : -1.0f) * static_cast<float>(i % 40);
    if (follow_tool(g, {x, 290.0f - 0.2f * static_cast<float>(i)})) g.direction = next_direction(base, g);
  }
  ASSERT_GT(g.anchored.size(), 30u) << "0.9^29 of 20 px is under 1 px";
  EXPECT_FLOAT_EQ(g.anchored.back().weight, least_branch_weight);
  EXPECT_FLOAT_EQ(g.tip.weight, least_branch_weight);
  for (std::size_t i = 1; i < g.anchored.size(); ++i)
    EXPECT_FLOAT_EQ(g.anchored[i].weight, std::max(least_branch_weight, g.anchored[i - 1].weight * branch_weight_decay)) << i;
}

TEST(Structuring, TheLiveBranchJoinsTheSkeletonsNodesAndEdges) {
  Skeleton s = initial_skeleton();
  BranchGesture g = begin_branch(SkeletonField(s), {640, 320});
  follow_tool(g, {640, 200});
  append_branch(g, s, 0);
  ASSERT_EQ(s.nodes.size(), 4u);
  ASSERT_EQ(s.edges.size(), 2u);
  EXPECT_EQ(s.edges[1].a, 2u);
  EXPECT_EQ(s.edges[1].b, 3u);
  EXPECT_EQ(s.nodes[3].position, glm::vec2(640, 200));
}

}  // namespace
}  // namespace sks::contour
