#pragma once
// The details that hang from a posturing branch move with it as rigid bodies (seed 000 §4.3,
// "Moving details accordingly"): those at the head keep their angle and distance to the edge
// (h, b_1); those at every other b_i but the tail move with b_i and turn so that the ratio
// angle(b_(i+1), b_i, p_k) / angle(b_(i+1), b_i, b_(i-1)) stays as it was. Placement is always
// from the skeleton as it was before the drag, so nothing drifts over a long drag.
//
// Angles are compared through a trig-free pseudo-angle and the turn is a normalised blend of the
// two neighbouring edges' turns: exact at the head and for straight joints, within a fraction
// of the joint's own bending elsewhere, and with no libm function in the simulation.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"

namespace sks::posture {

using Detail = PostureDetail;

// The sub-trees hanging from every branch node but the tail (`branch`: node indices, head first).
std::vector<Detail> find_details(const Skeleton& skeleton, std::span<const std::uint32_t> branch);

// Where a detail goes: x -> to + turn (x - from), with turn a unit complex number (cos, sin).
struct RigidMove {
  glm::dvec2 from{0.0};
  glm::dvec2 to{0.0};
  glm::dvec2 turn{1.0, 0.0};

  glm::dvec2 apply(glm::dvec2 x) const;
  glm::dvec2 undo(glm::dvec2 x) const;
};

// Each detail's move from `base` to the branch posed at `posed` (head first), in `details` order.
std::vector<RigidMove> detail_moves(const Skeleton& base, std::span<const std::uint32_t> branch,
                                    std::span<const glm::vec2> posed, std::span<const Detail> details);

// `base` with the branch's nodes at `posed` (head first) and every detail carried along.
Skeleton pose_skeleton(const Skeleton& base, std::span<const std::uint32_t> branch, std::span<const glm::vec2> posed,
                       std::span<const Detail> details);

}  // namespace sks::posture
