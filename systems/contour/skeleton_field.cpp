#include "systems/contour/skeleton_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>

namespace sks::contour {

namespace {

struct Box {
  glm::dvec2 lo{std::numeric_limits<double>::max()};
  glm::dvec2 hi{std::numeric_limits<double>::lowest()};
};

// Cells per axis are capped so a stray far node cannot allocate an enormous grid.
constexpr int max_cells_per_axis = 512;

}  // namespace

std::vector<ContourSourceEdge> source_edges(const Skeleton& skeleton) {
  std::vector<ContourSourceEdge> edges;
  edges.reserve(skeleton.edges.size());
  for (const SkeletonEdge& edge : skeleton.edges) {
    if (edge.a >= skeleton.nodes.size() || edge.b >= skeleton.nodes.size() || edge.a == edge.b) continue;
    edges.push_back({skeleton.nodes[edge.a], skeleton.nodes[edge.b]});
  }
  return edges;
}

AxisBox edge_support(const Skeleton& skeleton, const SkeletonEdge& edge) {
  const SkeletonNode& a = skeleton.nodes[edge.a];
  const SkeletonNode& b = skeleton.nodes[edge.b];
  const double scale = edge.carves ? carving_reach : 1.0;
  return support_box({glm::dvec2(a.position), glm::dvec2(b.position), scale * a.weight, scale * b.weight});
}

SkeletonField::SkeletonField(const Skeleton& skeleton) {
  std::vector<EdgeGeometry> geometry;
  geometry.reserve(skeleton.edges.size());
  for (const SkeletonEdge& edge : skeleton.edges) {
    if (edge.a >= skeleton.nodes.size() || edge.b >= skeleton.nodes.size() || edge.a == edge.b) continue;
    const SkeletonNode& a = skeleton.nodes[edge.a];
    const SkeletonNode& b = skeleton.nodes[edge.b];
    const double scale = edge.carves ? carving_reach : 1.0;
    geometry.push_back({glm::dvec2(a.position), glm::dvec2(b.position), scale * a.weight, scale * b.weight});
    carves_.push_back(edge.carves);
  }
  if (geometry.empty()) return;
  edges_.reserve(geometry.size());
  for (const EdgeGeometry& e : geometry) edges_.emplace_back(e);
  Box all;
  min_weight_ = std::numeric_limits<double>::max();
  std::vector<double> reaches;
  reaches.reserve(geometry.size());
  for (const EdgeGeometry& e : geometry) {
    reaches.push_back(std::max(e.weight_a, e.weight_b));
    const AxisBox box = support_box(e);
    support_boxes_.emplace_back(box.lo.x, box.lo.y, box.hi.x, box.hi.y);
    all.lo = glm::min(all.lo, box.lo);
    all.hi = glm::max(all.hi, box.hi);
    min_weight_ = std::min({min_weight_, e.weight_a, e.weight_b});
    max_weight_ = std::max({max_weight_, e.weight_a, e.weight_b});
  }
  const glm::dvec2 extent = all.hi - all.lo;
  // Cells as wide as a typical edge's support: small details share a cell with few others, and
  // the few heavy edges simply cover more cells.
  std::nth_element(reaches.begin(), reaches.begin() + static_cast<std::ptrdiff_t>(reaches.size() / 2), reaches.end());
  const double typical_reach = kernel_support * reaches[reaches.size() / 2];
  cell_size_ = std::max({typical_reach, extent.x / max_cells_per_axis, extent.y / max_cells_per_axis, 1e-6});
  origin_ = all.lo;
  columns_ = std::max(1, static_cast<int>(std::ceil(extent.x / cell_size_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(extent.y / cell_size_)));

  // Two passes (count, then fill) give a compact table with edges in ascending order per cell,
  // so the field sums its terms in the same order on every run.
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  std::vector<std::uint32_t> counts(cells + 1, 0);
  auto for_cells_of = [&](const EdgeGeometry& e, auto&& visit) {
    const AxisBox box = support_box(e);
    const int x0 = std::clamp(static_cast<int>((box.lo.x - origin_.x) / cell_size_), 0, columns_ - 1);
    const int x1 = std::clamp(static_cast<int>((box.hi.x - origin_.x) / cell_size_), 0, columns_ - 1);
    const int y0 = std::clamp(static_cast<int>((box.lo.y - origin_.y) / cell_size_), 0, rows_ - 1);
    const int y1 = std::clamp(static_cast<int>((box.hi.y - origin_.y) / cell_size_), 0, rows_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) visit(static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) + x);
  };
  for (const EdgeGeometry& e : geometry) for_cells_of(e, [&](std::size_t cell) { ++counts[cell + 1]; });
  for (std::size_t c = 0; c < cells; ++c) counts[c + 1] += counts[c];
  cell_starts_ = counts;
  cell_edges_.resize(counts[cells]);
  for (std::uint32_t i = 0; i < geometry.size(); ++i)
    for_cells_of(geometry[i], [&](std::size_t cell) { cell_edges_[counts[cell]++] = i; });
}

int SkeletonField::cell_index(glm::dvec2 p) const {
  const glm::dvec2 local = (p - origin_) / cell_size_;
  if (!(local.x >= 0.0 && local.y >= 0.0 && local.x < columns_ && local.y < rows_)) return -1;
  return static_cast<int>(local.y) * columns_ + static_cast<int>(local.x);
}

bool SkeletonField::unreachable(glm::dvec2 p) const {
  const int cell = cell_index(p);
  return cell < 0 || cell_starts_[static_cast<std::size_t>(cell)] == cell_starts_[static_cast<std::size_t>(cell) + 1];
}

FieldSample SkeletonField::sample(glm::dvec2 p) const {
  FieldSample result;
  const int cell = cell_index(p);
  if (cell < 0) return result;
  const std::uint32_t begin = cell_starts_[static_cast<std::size_t>(cell)];
  const std::uint32_t end = cell_starts_[static_cast<std::size_t>(cell) + 1];
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint32_t e = cell_edges_[i];
    if (!reaches(e, p)) continue;
    if (!carves_[e]) {
      accumulate_edge(edges_[e], p, result);
      continue;
    }
    FieldSample cut;
    accumulate_edge(edges_[e], p, cut);
    result.value -= cut.value;
    result.gradient -= cut.gradient;
  }
  return result;
}

}  // namespace sks::contour
