#include "systems/contour/dirty_region.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <iterator>

#include "systems/contour/scalis_edge.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

namespace {

constexpr std::size_t max_changed_edges = 48;

// Edges are compared by their bits, not their values: a total order (NaN included) that
// std::sort can rely on, and an equality that sees every change.
struct KeyedEdge {
  std::array<std::uint32_t, 6> key{};
  ContourSourceEdge edge;

  explicit KeyedEdge(const ContourSourceEdge& e)
      : key{std::bit_cast<std::uint32_t>(e.a.position.x), std::bit_cast<std::uint32_t>(e.a.position.y),
            std::bit_cast<std::uint32_t>(e.a.weight),     std::bit_cast<std::uint32_t>(e.b.position.x),
            std::bit_cast<std::uint32_t>(e.b.position.y), std::bit_cast<std::uint32_t>(e.b.weight)},
        edge(e) {}
  bool operator<(const KeyedEdge& other) const { return key < other.key; }
};

AxisBox support_of(const ContourSourceEdge& e) {
  return support_box({glm::dvec2(e.a.position), glm::dvec2(e.b.position), e.a.weight, e.b.weight});
}

// The edges of `from` that `without` does not have, once per match.
std::vector<KeyedEdge> difference(const std::vector<KeyedEdge>& from, const std::vector<KeyedEdge>& without) {
  std::vector<KeyedEdge> left;
  std::set_difference(from.begin(), from.end(), without.begin(), without.end(), std::back_inserter(left));
  return left;
}

}  // namespace

std::vector<AxisBox> dirty_region(std::span<const ContourSourceEdge> before, std::span<const ContourSourceEdge> after) {
  // A stroke appends to the skeleton or moves its last nodes: comparing place by place finds the
  // few changed edges in one pass, and only those are sorted.
  std::vector<KeyedEdge> old_edges;
  std::vector<KeyedEdge> new_edges;
  const std::size_t common = std::min(before.size(), after.size());
  for (std::size_t i = 0; i < common; ++i) {
    KeyedEdge old_edge(before[i]);
    KeyedEdge new_edge(after[i]);
    if (old_edge.key == new_edge.key) continue;
    old_edges.push_back(old_edge);
    new_edges.push_back(new_edge);
  }
  for (std::size_t i = common; i < before.size(); ++i) old_edges.emplace_back(before[i]);
  for (std::size_t i = common; i < after.size(); ++i) new_edges.emplace_back(after[i]);
  std::sort(old_edges.begin(), old_edges.end());
  std::sort(new_edges.begin(), new_edges.end());

  std::vector<AxisBox> boxes;
  for (const KeyedEdge& e : difference(old_edges, new_edges)) boxes.push_back(support_of(e.edge));
  for (const KeyedEdge& e : difference(new_edges, old_edges)) boxes.push_back(support_of(e.edge));
  if (boxes.empty()) return boxes;
  if (boxes.size() > max_changed_edges) {
    AxisBox all = boxes.front();
    for (const AxisBox& b : boxes) all = all.united(b);
    return {all};
  }
  return merge_overlapping(std::move(boxes));
}

std::vector<AxisBox> dirty_region(const Skeleton& before, const Skeleton& after) {
  return dirty_region(source_edges(before), source_edges(after));
}

}  // namespace sks::contour
