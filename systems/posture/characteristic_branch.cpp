#include "systems/posture/characteristic_branch.hpp"

#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

#include "systems/structuring/branch_joining.hpp"

namespace sks::posture {

namespace {

std::uint32_t other_end(const SkeletonEdge& e, std::uint32_t node) { return e.a == node ? e.b : e.a; }
// Carving edges are cuts, not structure: a branch never runs along one.
bool touches(const SkeletonEdge& e, std::uint32_t node) { return !e.carves && (e.a == node || e.b == node); }

std::size_t edges_at_or_above(const Skeleton& s, std::uint32_t node, std::int32_t rank) {
  std::size_t n = 0;
  for (const SkeletonEdge& e : s.edges) n += touches(e, node) && e.rank >= rank ? 1 : 0;
  return n;
}

// q at a node: the incident edge of highest rank, then the one whose other end is nearest p.
std::uint32_t edge_at_node(const Skeleton& s, std::uint32_t node, glm::vec2 p) {
  std::uint32_t best = 0;
  bool found = false;
  for (std::uint32_t i = 0; i < s.edges.size(); ++i) {
    const SkeletonEdge& e = s.edges[i];
    if (!touches(e, node)) continue;
    if (!found) {
      best = i;
      found = true;
      continue;
    }
    const SkeletonEdge& b = s.edges[best];
    const float d = glm::length(s.nodes[other_end(e, node)].position - p);
    const float best_d = glm::length(s.nodes[other_end(b, node)].position - p);
    if (e.rank > b.rank || (e.rank == b.rank && d < best_d)) best = i;
  }
  return best;
}

// From `from` along edge `via`, on through every node where exactly one other edge has rank >= r.
// Returns the nodes after `from`, in order; stops at a node already in `visited` (a cycle).
std::vector<std::uint32_t> grow(const Skeleton& s, std::uint32_t from, std::uint32_t via, std::int32_t rank,
                                std::vector<bool>& visited) {
  std::vector<std::uint32_t> out;
  std::uint32_t node = from;
  std::uint32_t edge = via;
  for (;;) {
    std::uint32_t next_edge = 0;
    std::size_t ways_on = 0;
    for (std::uint32_t i = 0; i < s.edges.size(); ++i)
      if (i != edge && touches(s.edges[i], node) && s.edges[i].rank >= rank) {
        next_edge = i;
        ++ways_on;
      }
    if (ways_on != 1) return out;
    const std::uint32_t next = other_end(s.edges[next_edge], node);
    if (visited[next]) return out;
    visited[next] = true;
    out.push_back(next);
    node = next;
    edge = next_edge;
  }
}

}  // namespace

CharacteristicBranch characteristic_branch(const Skeleton& s, glm::vec2 p) {
  CharacteristicBranch branch;
  if (std::none_of(s.edges.begin(), s.edges.end(), [](const SkeletonEdge& e) { return !e.carves; })) return branch;
  const contour::BranchAnchor q = contour::strongest_point(s, p);
  const std::uint32_t edge = q.splits_edge ? q.edge : edge_at_node(s, q.node, p);
  const SkeletonEdge& grabbed = s.edges[edge];
  branch.rank = grabbed.rank;
  branch.grabbed_edge = edge;
  std::vector<bool> visited(s.nodes.size(), false);
  visited[grabbed.a] = visited[grabbed.b] = true;
  // side_a: beyond a, away from b; side_b: beyond b.
  const std::vector<std::uint32_t> side_a = grow(s, grabbed.a, edge, branch.rank, visited);
  const std::vector<std::uint32_t> side_b = grow(s, grabbed.b, edge, branch.rank, visited);
  const std::uint32_t end_a = side_a.empty() ? grabbed.a : side_a.back();
  const std::uint32_t end_b = side_b.empty() ? grabbed.b : side_b.back();
  const std::size_t count_a = edges_at_or_above(s, end_a, branch.rank);
  const std::size_t count_b = edges_at_or_above(s, end_b, branch.rank);
  bool head_is_a = count_a < count_b;
  if (count_a == count_b)
    head_is_a = side_a.size() != side_b.size()
                    ? side_a.size() < side_b.size()
                    : glm::length(s.nodes[end_a].position - p) <= glm::length(s.nodes[end_b].position - p);
  // b_0 is the head-side end of q's edge; the chain runs from there to the tail.
  const std::uint32_t b0 = head_is_a ? grabbed.a : grabbed.b;
  const std::uint32_t b1 = head_is_a ? grabbed.b : grabbed.a;
  const std::vector<std::uint32_t>& towards_tail = head_is_a ? side_b : side_a;
  branch.nodes = {b0, b1};
  branch.nodes.insert(branch.nodes.end(), towards_tail.begin(), towards_tail.end());
  return branch;
}

}  // namespace sks::posture
