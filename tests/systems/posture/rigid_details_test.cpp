#include "systems/posture/rigid_details.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace sks::posture {
namespace {

// A neck 2-1 (head 2, tail 1) on a body 0-1, with two ears on the head and a tuft mid-neck.
Skeleton with_details() {
  Skeleton s;
  s.nodes = {{{400, 400}, 60}, {{700, 400}, 40}, {{700, 200}, 25}, {{680, 150}, 8}, {{720, 150}, 8}, {{700, 300}, 30},
             {{740, 300}, 6}, {{680, 120}, 5}};
  s.edges = {{0, 1, 0}, {1, 5, -1}, {5, 2, -1}, {2, 3, -2}, {2, 4, -2}, {5, 6, -3}, {3, 7, -3}};
  return s;
}

const std::vector<std::uint32_t> neck{2, 5, 1};

TEST(RigidDetails, EachSubTreeIsFoundWhereItHangs) {
  const std::vector<Detail> details = find_details(with_details(), neck);
  ASSERT_EQ(details.size(), 3u) << "two ears at the head, the tuft mid-neck; nothing at the tail";
  EXPECT_EQ(details[0].at, 0u);
  EXPECT_EQ(details[0].nodes, (std::vector<std::uint32_t>{3, 7})) << "an ear and what hangs from it";
  EXPECT_EQ(details[1].nodes, (std::vector<std::uint32_t>{4}));
  EXPECT_EQ(details[2].at, 1u);
}

TEST(RigidDetails, DetailsOnAMovedHeadKeepTheirPairwiseDistances) {
  const Skeleton base = with_details();
  const std::vector<Detail> details = find_details(base, neck);
  // The neck bent to the right: head at (800, 240), middle at (730, 310).
  const std::vector<glm::vec2> posed{{800, 240}, {730, 310}, {700, 400}};
  const Skeleton out = pose_skeleton(base, neck, posed, details);
  EXPECT_EQ(out.nodes[0].position, base.nodes[0].position) << "the body does not move";
  EXPECT_EQ(out.nodes[1].position, base.nodes[1].position) << "nor the tail";
  for (const std::uint32_t a : {2u, 3u, 4u, 7u})
    for (const std::uint32_t b : {2u, 3u, 4u, 7u})
      EXPECT_NEAR(glm::distance(out.nodes[a].position, out.nodes[b].position),
                  glm::distance(base.nodes[a].position, base.nodes[b].position), 1e-3f)
          << a << "-" << b;
  // The ears keep their angle to the edge (h, b_1).
  const glm::vec2 before = glm::normalize(base.nodes[3].position - base.nodes[2].position);
  const glm::vec2 after = glm::normalize(out.nodes[3].position - out.nodes[2].position);
  const glm::vec2 edge_before = glm::normalize(base.nodes[5].position - base.nodes[2].position);
  const glm::vec2 edge_after = glm::normalize(posed[1] - posed[0]);
  EXPECT_NEAR(glm::dot(before, edge_before), glm::dot(after, edge_after), 1e-4f);
  EXPECT_EQ(out.nodes[3].weight, base.nodes[3].weight);
}

TEST(RigidDetails, AMidBranchDetailMovesWithItsNodeAndKeepsItsLength) {
  const Skeleton base = with_details();
  const std::vector<glm::vec2> posed{{800, 240}, {730, 310}, {700, 400}};
  const Skeleton out = pose_skeleton(base, neck, posed, find_details(base, neck));
  EXPECT_NEAR(glm::distance(out.nodes[6].position, out.nodes[5].position),
              glm::distance(base.nodes[6].position, base.nodes[5].position), 1e-3f);
  EXPECT_EQ(out.nodes[5].position, posed[1]);
  // It stays on the same side of the neck.
  const auto side = [](glm::vec2 along, glm::vec2 v) { return along.x * v.y - along.y * v.x; };
  EXPECT_GT(side(posed[0] - posed[2], out.nodes[6].position - out.nodes[5].position) *
                side(base.nodes[2].position - base.nodes[1].position, base.nodes[6].position - base.nodes[5].position),
            0.0f);
}

}  // namespace
}  // namespace sks::posture
