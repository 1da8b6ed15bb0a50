#pragma once
// The characteristic branch of a posturing stroke (seed 000 §4.3): the part of the skeleton that
// the grabbed contour point p belongs to, at the level of detail the user means, found with no
// choice made by the user.
//  1. p goes to q, the skeleton point that influences it most; q's edge gives the rank r. At a
//     node, the incident edge of highest rank whose other end is nearest p.
//  2. The edge grows into a chain through nodes where it is the only way on at rank >= r.
//  3. The head h is the chain's end with fewer edges of rank >= r (a free end rather than a
//     junction); on a tie, the end fewer edges away from q, then the end nearer p. The tail t
//     stays anchored.
//  4. The chain is cut at q's edge: its head-side end becomes b_0, so the part between p and the
//     old head stays as it is (it follows rigidly).

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "components/skeleton.hpp"

namespace sks::posture {

struct CharacteristicBranch {
  std::vector<std::uint32_t> nodes;  // b_0 = h .. b_n = t; empty when the skeleton has no edge
  std::int32_t rank = 0;             // the level of detail r
  std::uint32_t grabbed_edge = 0;    // q's edge
};

CharacteristicBranch characteristic_branch(const Skeleton& skeleton, glm::vec2 p);

}  // namespace sks::posture
