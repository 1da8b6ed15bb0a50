#include "systems/contour/branch_joining.hpp"

#include <limits>

#include <glm/geometric.hpp>

#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

namespace {

constexpr int link_samples = 16;

// Whether the link from b_0 to q runs inside the shape as it was before the branch.
bool link_stays_inside(const SkeletonField& shape, glm::vec2 from, glm::vec2 to) {
  for (int i = 0; i <= link_samples; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(link_samples);
    if (shape.value(glm::dvec2(from + t * (to - from))) < iso_value) return false;
  }
  return true;
}

std::uint32_t split_edge(Skeleton& s, const BranchAnchor& at) {
  const SkeletonEdge old = s.edges[at.edge];
  const auto node = static_cast<std::uint32_t>(s.nodes.size());
  s.nodes.push_back({at.position, at.weight});
  s.edges[at.edge] = {old.a, node, old.rank};
  s.edges.push_back({node, old.b, old.rank});
  return node;
}

}  // namespace

BranchAnchor strongest_point(const Skeleton& s, glm::vec2 p) {
  BranchAnchor best;
  float best_ratio = std::numeric_limits<float>::max();
  for (std::uint32_t e = 0; e < s.edges.size(); ++e) {
    const SkeletonNode& a = s.nodes[s.edges[e].a];
    const SkeletonNode& b = s.nodes[s.edges[e].b];
    const glm::vec2 ab = b.position - a.position;
    const float length_squared = glm::dot(ab, ab);
    float t = length_squared > 0.0f ? glm::dot(p - a.position, ab) / length_squared : 0.0f;
    t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
    const glm::vec2 c = a.position + t * ab;
    const float weight = a.weight + t * (b.weight - a.weight);
    const float ratio = glm::length(p - c) / weight;
    if (ratio < best_ratio) {
      best_ratio = ratio;
      best = {c, 0, t > 0.0f && t < 1.0f, e, t, weight};
      if (!best.splits_edge) best.node = t <= 0.0f ? s.edges[e].a : s.edges[e].b;
    }
  }
  return best;
}

BranchAnchor nearest_node(const Skeleton& s, glm::vec2 p) {
  BranchAnchor best;
  float best_distance = std::numeric_limits<float>::max();
  for (std::uint32_t n = 0; n < s.nodes.size(); ++n) {
    const float d = glm::length(s.nodes[n].position - p);
    if (d < best_distance) {
      best_distance = d;
      best = {s.nodes[n].position, n, false, 0, 0.0f, s.nodes[n].weight};
    }
  }
  return best;
}

std::int32_t largest_rank_at(const Skeleton& s, std::uint32_t node) {
  bool any = false;
  std::int32_t rank = 0;
  for (const SkeletonEdge& e : s.edges)
    if (e.a == node || e.b == node) {
      rank = any ? std::max(rank, e.rank) : e.rank;
      any = true;
    }
  return rank;
}

BranchAnchor join_branch(Skeleton& s, const BranchGesture& g) {
  const SkeletonNode b0 = g.anchored.front();
  const bool had_skeleton = !s.edges.empty();
  BranchAnchor anchor;
  std::int32_t rank = 0;
  if (had_skeleton) {
    const SkeletonField shape(s);
    const BranchAnchor strongest = strongest_point(s, b0.position);
    const BranchAnchor nearest = nearest_node(s, b0.position);
    anchor = link_stays_inside(shape, b0.position, nearest.position) ? nearest : strongest;
    rank = anchor.splits_edge ? s.edges[anchor.edge].rank : largest_rank_at(s, anchor.node);
    // Closer to the contour than to the skeleton: a detail. The distance to the skeleton is to
    // the point that influences b_0 most, whichever anchor the link then uses.
    if (glm::length(b0.position - strongest.position) > b0.weight) rank -= 1;
    if (anchor.splits_edge) anchor.node = split_edge(s, anchor);
  }
  const auto first = static_cast<std::uint32_t>(s.nodes.size());
  append_branch(g, s, rank);
  if (had_skeleton) s.edges.push_back({anchor.node, first, rank});
  ++s.revision;
  return anchor;
}

}  // namespace sks::contour
