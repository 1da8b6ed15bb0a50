#pragma once
// A random branching skeleton like a designer's (notes/contour.md §2.2): weights decay by 0.9 per
// node from 40 px down to 6, edges about as long as the weight, parts that do not overlap.
// No GoogleTest here, so benchmarks use it too.

#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>

#include "components/skeleton.hpp"
#include "engine/core/prng.hpp"

namespace sks::test {

inline Skeleton random_tree_skeleton(std::uint32_t edge_count, std::uint64_t seed = 7) {
  Skeleton s;
  Prng prng(seed);
  s.nodes.push_back({{640.0f, 360.0f}, 40.0f});
  std::vector<glm::vec2> heading{{1.0f, 0.0f}};
  // A new node must keep clear of every node but its parent, so parts do not pile up.
  auto clear_of_others = [&](glm::vec2 p, float w, std::uint32_t parent) {
    for (std::uint32_t i = 0; i < s.nodes.size(); ++i)
      if (i != parent && glm::length(s.nodes[i].position - p) < 0.9f * (w + s.nodes[i].weight)) return false;
    return true;
  };
  // Breadth first from the centre: each node tries a few children turned by up to about 50
  // degrees either way (up to 8 tries for 2 or 3 children), so the tree spreads outwards like a coral (rotations by exact rational
  // steps, no transcendentals in test data either).
  std::vector<std::uint32_t> frontier{0};
  for (std::size_t next = 0; next < frontier.size() && s.edges.size() < edge_count; ++next) {
    const std::uint32_t parent = frontier[next];
    const int children = parent == 0 ? 4 : 2 + static_cast<int>(prng.next_below(2));
    int made = 0;
    for (int c = 0; c < 8 && made < children && s.edges.size() < edge_count; ++c) {
      const glm::vec2 d0 = parent == 0 ? glm::vec2(c % 2 == 0 ? 1.0f : 0.0f, c % 2 == 0 ? 0.0f : 1.0f) * (c < 2 ? 1.0f : -1.0f)
                                       : heading[parent];
      const float turn = parent == 0 ? 0.0f : prng.next_unit_float() * 2.4f - 1.2f;
      const glm::vec2 dir = glm::normalize(glm::vec2(d0.x - turn * d0.y, d0.y + turn * d0.x));
      const SkeletonNode from = s.nodes[parent];
      const float weight = std::max(6.0f, from.weight * 0.9f);
      const glm::vec2 to = from.position + dir * (weight * 1.2f);
      if (!clear_of_others(to, weight, parent)) continue;
      s.nodes.push_back({to, weight});
      heading.push_back(dir);
      s.edges.push_back({parent, static_cast<std::uint32_t>(s.nodes.size() - 1), 0});
      frontier.push_back(static_cast<std::uint32_t>(s.nodes.size() - 1));
      ++made;
    }
  }
  s.revision = 1;
  return s;
}

}  // namespace sks::test
