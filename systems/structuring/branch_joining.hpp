#pragma once
// Face of systems/structuring (tests/house_rules_test.cpp lists it): other capabilities may include it.
// Joining a finished structuring branch to the skeleton (seed 000 §4.2, "Connect a branch to
// Sk_c - hierarchy"). The branch's first vertex b_0 links to one of three anchors:
//   q_grad    the skeleton point that influences b_0 most; usually inside an edge, which the link
//             then splits;
//   q_nearest the node nearest to b_0;
//   q_union   the node whose disc (centre, radius = weight) holds b_0 deepest: the node a
//             union-of-discs reading of the skeleton would attach b_0 to.
// The one chosen changes the visible contour least: the cost of a link is the largest distance
// its field moves the contour the user sees (to first order, F_link / |grad F| at each contour
// sample). A split adds a node and an edge, so q_grad must beat the best node by more than
// split_penalty pixels.
// The branch's rank: a branch that starts closer to the contour than to the skeleton
// (|b_0 - q_grad| > w_0: the distance to the skeleton, whichever anchor the link uses) is a
// detail, one rank below the largest rank at the anchor; otherwise it takes that rank.

#include <cstdint>
#include <span>

#include <glm/vec2.hpp>

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "systems/structuring/structuring.hpp"

namespace sks::contour {

inline constexpr float split_penalty = 1.0f;  // pixels of contour change a split must save

enum class AnchorKind : std::uint8_t { gradient, nearest, disc_union };

struct BranchAnchor {
  AnchorKind kind = AnchorKind::nearest;
  glm::vec2 position{0.0f};
  std::uint32_t node = 0;       // the anchor's node once joined
  bool splits_edge = false;     // q_grad inside an edge
  std::uint32_t edge = 0;       // the edge it splits
  float along = 0.0f;           // where on that edge, 0..1
  float weight = 0.0f;
  float visible_change = 0.0f;  // pixels: how far the link moves the contour
};

// The skeleton point that influences p most: on the edge where |p - c(t)| / s(t) is smallest.
BranchAnchor strongest_point(const Skeleton& skeleton, glm::vec2 p);
BranchAnchor nearest_node(const Skeleton& skeleton, glm::vec2 p);
// The node minimising |p - n| - w_n.
BranchAnchor union_node(const Skeleton& skeleton, glm::vec2 p);

// The largest first-order displacement of `contour` (the iso-line of `shape`) caused by adding
// the edge from `from` to `anchor`.
float visible_change(const SkeletonField& shape, std::span<const ContourLoop> contour, const SkeletonNode& from,
                     const BranchAnchor& anchor);

// The anchor for a branch starting at `b0`, with `shape` the field of the skeleton plus the
// branch and `contour` its iso-line.
BranchAnchor choose_anchor(const Skeleton& skeleton, const SkeletonField& shape, std::span<const ContourLoop> contour,
                           const SkeletonNode& b0);

// The largest rank among the edges at a node (0 when none).
std::int32_t largest_rank_at(const Skeleton& skeleton, std::uint32_t node);

// Adds the branch to `skeleton`, linked at the chosen anchor, with its rank; bumps the revision.
// `contour` is the shape the user sees at the end of the stroke (skeleton plus branch). Returns
// the anchor used.
BranchAnchor join_branch(Skeleton& skeleton, const BranchGesture& gesture, std::span<const ContourLoop> contour);

}  // namespace sks::contour
