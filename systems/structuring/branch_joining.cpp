#include "systems/structuring/branch_joining.hpp"

#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

namespace {

// Nodes on an edge that adds to the shape: a carving branch's nodes anchor nothing.
std::vector<bool> structural_nodes(const Skeleton& s) {
  std::vector<bool> structural(s.nodes.size(), false);
  for (const SkeletonEdge& e : s.edges)
    if (!e.carves) structural[e.a] = structural[e.b] = true;
  return structural;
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
    if (s.edges[e].carves) continue;  // a cut is not part of the shape's structure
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
      best = {AnchorKind::gradient, c, 0, t > 0.0f && t < 1.0f, e, t, weight, 0.0f};
      if (!best.splits_edge) best.node = t <= 0.0f ? s.edges[e].a : s.edges[e].b;
    }
  }
  return best;
}

BranchAnchor nearest_node(const Skeleton& s, glm::vec2 p) {
  BranchAnchor best;
  float best_distance = std::numeric_limits<float>::max();
  const std::vector<bool> structural = structural_nodes(s);
  for (std::uint32_t n = 0; n < s.nodes.size(); ++n) {
    if (!structural[n]) continue;
    const float d = glm::length(s.nodes[n].position - p);
    if (d < best_distance) {
      best_distance = d;
      best = {AnchorKind::nearest, s.nodes[n].position, n, false, 0, 0.0f, s.nodes[n].weight, 0.0f};
    }
  }
  return best;
}

BranchAnchor union_node(const Skeleton& s, glm::vec2 p) {
  BranchAnchor best;
  float best_depth = std::numeric_limits<float>::max();
  const std::vector<bool> structural = structural_nodes(s);
  for (std::uint32_t n = 0; n < s.nodes.size(); ++n) {
    if (!structural[n]) continue;
    const float depth = glm::length(s.nodes[n].position - p) - s.nodes[n].weight;
    if (depth < best_depth) {
      best_depth = depth;
      best = {AnchorKind::disc_union, s.nodes[n].position, n, false, 0, 0.0f, s.nodes[n].weight, 0.0f};
    }
  }
  return best;
}

float visible_change(const SkeletonField& shape, std::span<const ContourLoop> contour, const SkeletonNode& from,
                     const BranchAnchor& anchor) {
  const EdgeGeometry link{glm::dvec2(from.position), glm::dvec2(anchor.position), from.weight, anchor.weight};
  double largest = 0.0;
  for (const ContourLoop& loop : contour)
    for (const glm::vec2 point : loop.points) {
      const glm::dvec2 p(point);
      const double added = edge_value(link, p);
      if (added <= 0.0) continue;
      // Where the field is flat the first-order estimate blows up: count such a point as moving
      // by the smallest radius, which no real link should.
      const double slope = glm::length(shape.sample(p).gradient);
      const double moved = slope > added / shape.min_weight() ? added / slope : shape.min_weight();
      largest = std::max(largest, moved);
    }
  return static_cast<float>(largest);
}

BranchAnchor choose_anchor(const Skeleton& s, const SkeletonField& shape, std::span<const ContourLoop> contour,
                           const SkeletonNode& b0) {
  BranchAnchor candidates[] = {strongest_point(s, b0.position), nearest_node(s, b0.position), union_node(s, b0.position)};
  for (BranchAnchor& c : candidates) c.visible_change = visible_change(shape, contour, b0, c);
  const BranchAnchor& nodes_best =
      candidates[2].visible_change < candidates[1].visible_change ? candidates[2] : candidates[1];
  const BranchAnchor& gradient = candidates[0];
  const float gradient_cost = gradient.visible_change + (gradient.splits_edge ? split_penalty : 0.0f);
  return gradient_cost < nodes_best.visible_change ? gradient : nodes_best;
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

BranchAnchor join_branch(Skeleton& s, const BranchGesture& g, std::span<const ContourLoop> contour) {
  const SkeletonNode b0 = g.anchored.front();
  const bool had_skeleton = std::any_of(s.edges.begin(), s.edges.end(), [](const SkeletonEdge& e) { return !e.carves; });
  BranchAnchor anchor;
  std::int32_t rank = 0;
  if (had_skeleton) {
    Skeleton with_branch = s;
    append_branch(g, with_branch, 0);
    anchor = choose_anchor(s, SkeletonField(with_branch), contour, b0);
    rank = anchor.splits_edge ? s.edges[anchor.edge].rank : largest_rank_at(s, anchor.node);
    // Closer to the contour than to the skeleton: a detail. The distance to the skeleton is to
    // the point that influences b_0 most, whichever anchor the link then uses.
    if (glm::length(b0.position - strongest_point(s, b0.position).position) > b0.weight) rank -= 1;
    if (anchor.splits_edge) anchor.node = split_edge(s, anchor);
  }
  const auto first = static_cast<std::uint32_t>(s.nodes.size());
  append_branch(g, s, rank);
  if (had_skeleton) s.edges.push_back({anchor.node, first, rank});
  ++s.revision;
  return anchor;
}

}  // namespace sks::contour
