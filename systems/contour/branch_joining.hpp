#pragma once
// Joining a finished structuring branch to the skeleton (seed 000 §4.2, "Connect a branch to
// Sk_c - hierarchy"). The branch's first vertex b_0 links to an anchor q: the nearest node
// (q_nearest) when the link stays inside the shape, as the paper prefers it (no edge is split);
// otherwise the skeleton point that influences b_0 most (q_grad), splitting its edge. The
// branch's rank: a branch that starts closer to the contour than to the skeleton
// (|b_0 - q_grad| > w_0: the distance to the skeleton, whichever anchor the link uses) is a
// detail, one rank below the largest rank at q; otherwise it takes that rank. The paper's third candidate, q_union, is not implemented yet.

#include <cstdint>

#include <glm/vec2.hpp>

#include "components/skeleton.hpp"
#include "systems/contour/structuring.hpp"

namespace sks::contour {

struct BranchAnchor {
  glm::vec2 position{0.0f};
  std::uint32_t node = 0;       // the anchor's node once joined
  bool splits_edge = false;     // q_grad inside an edge
  std::uint32_t edge = 0;       // the edge it splits
  float along = 0.0f;           // where on that edge, 0..1
  float weight = 0.0f;
};

// The skeleton point that influences p most: on the edge where |p - c(t)| / s(t) is smallest.
BranchAnchor strongest_point(const Skeleton& skeleton, glm::vec2 p);
BranchAnchor nearest_node(const Skeleton& skeleton, glm::vec2 p);

// The largest rank among the edges at a node (0 when none).
std::int32_t largest_rank_at(const Skeleton& skeleton, std::uint32_t node);

// Adds the branch to `skeleton`, linked at the chosen anchor, with its rank; bumps the revision.
// Returns the anchor used.
BranchAnchor join_branch(Skeleton& skeleton, const BranchGesture& gesture);

}  // namespace sks::contour
