#include "systems/contour/skeleton_field.hpp"

#include <gtest/gtest.h>

#include "tests/support/random_skeleton.hpp"

namespace sks::contour {
namespace {

TEST(SkeletonField, TheGridGivesTheSameFieldAsSummingEveryEdge) {
  const Skeleton skeleton = test::random_tree_skeleton(300);
  const SkeletonField field(skeleton);
  Prng prng(3);
  int reached = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec2 lo = field.lower_corner();
    const glm::dvec2 hi = field.upper_corner();
    const glm::dvec2 p(lo.x + (hi.x - lo.x) * prng.next_unit_float(), lo.y + (hi.y - lo.y) * prng.next_unit_float());
    FieldSample brute;
    for (const SkeletonEdge& e : skeleton.edges) {
      const SkeletonNode& a = skeleton.nodes[e.a];
      const SkeletonNode& b = skeleton.nodes[e.b];
      accumulate_edge({glm::dvec2(a.position), glm::dvec2(b.position), a.weight, b.weight}, p, brute);
    }
    const FieldSample fast = field.sample(p);
    ASSERT_NEAR(fast.value, brute.value, 1e-12 + 1e-12 * brute.value);
    ASSERT_NEAR(fast.gradient.x, brute.gradient.x, 1e-12);
    if (brute.value > 0.0) ++reached;
    if (field.unreachable(p)) {
      ASSERT_EQ(brute.value, 0.0);
    }
  }
  EXPECT_GT(reached, 100);
}

TEST(SkeletonField, BadEdgesAreSkippedNotFollowed) {
  Skeleton s;
  s.nodes = {{{0, 0}, 10}, {{100, 0}, 10}};
  s.edges = {{0, 1, 0}, {0, 7, 0}, {1, 1, 0}};
  const SkeletonField field(s);
  EXPECT_NEAR(field.value({50, 10}), 1.0, 1e-3);
  EXPECT_TRUE(SkeletonField(Skeleton{}).empty());
  EXPECT_EQ(SkeletonField(Skeleton{}).value({0, 0}), 0.0);
}

}  // namespace
}  // namespace sks::contour
