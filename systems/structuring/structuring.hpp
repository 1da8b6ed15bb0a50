#pragma once
// The pieces of the structuring operator (seed 000 §4.2) that capture a gesture as a branch.
// The branch's first weight is the shape's "dimension" where the stroke starts. Each later vertex
// weighs 0.9 times the previous one, down to a least weight. A vertex is anchored when the tip
// strays from the half-line [b_k, b_k + d) by more than the weight w_k, where d = -grad F(b_k) is
// the direction in which the shape changes least, so a straight gesture makes one long edge
// instead of many short ones.
// The tip follows the tool through the egg guide (egg_guide.hpp), 1:1 only along d.

#include <vector>

#include <glm/vec2.hpp>

#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

inline constexpr float branch_weight_decay = 0.9f;
// No branch tapers thinner than this (canvas pixels): a thinner part would not show as more than
// a hairline, nor could a pen grab it, and the contour's lattice is as fine as the thinnest
// weight, so tips tapered to a fraction of a pixel made every extraction cost seconds.
inline constexpr float least_branch_weight = 3.0f;

// The weight of the vertex after one of weight `w`.
inline float tapered(float w) { return w * branch_weight_decay > least_branch_weight ? w * branch_weight_decay : least_branch_weight; }

// The distance from p to the contour along the field's gradient: the radius of the shape there.
// 0 where no part of the shape reaches p.
double dimension_at(const SkeletonField& field, glm::dvec2 p);

// -grad F at p, normalised; `fallback` where the field is flat (at a symmetry centre, say).
glm::vec2 least_change_direction(const SkeletonField& field, glm::vec2 p, glm::vec2 fallback);

// Distance from p to the half-line that starts at `origin` and runs along the unit `direction`.
float distance_to_half_line(glm::vec2 p, glm::vec2 origin, glm::vec2 direction);

// A gesture that starts at `start` inside the shape whose field is `shape`.
BranchGesture begin_branch(const SkeletonField& shape, glm::vec2 start);

// Adds the gesture's nodes (anchored chain and tip) and edges to `skeleton`, every edge of `rank`
// (and carving, for material removal): the live shape while the stroke goes on.
void append_branch(const BranchGesture& gesture, Skeleton& skeleton, std::int32_t rank, bool carves = false);

// Moves the tip to `tool` as the egg guide projects it. Returns true when that anchored the tip
// as a new vertex; then `direction` must be set from the field with the anchored chain (next_direction).
bool follow_tool(BranchGesture& gesture, glm::vec2 tool);

// d at the newest anchor, from the field of the base skeleton plus the anchored chain.
glm::vec2 next_direction(const Skeleton& base, const BranchGesture& gesture);

}  // namespace sks::contour
