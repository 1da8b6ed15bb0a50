#pragma once
// Face of systems/contour (tests/house_rules_test.cpp lists it): other capabilities may include it.
// The convolution field of a whole skeleton, with a uniform grid over the edges' supports so a
// query evaluates only the one or two edges that can reach it, however large the skeleton is.
// Built from a Skeleton in a few microseconds; rebuilt whenever the skeleton changes. Carving
// edges (material removal) subtract their term: the cut is as smooth as the shape.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "systems/contour/axis_box.hpp"
#include "systems/contour/scalis_edge.hpp"

namespace sks::contour {

// A carving edge acts with half its weights. Next to the contour, where the shape's field is
// about 1, any subtraction removes material, so a full-weight cut would clear a band of twice
// its weight (the kernel's support); at half weight the band near the contour is about the
// weight, and deep inside (field 2.7 on an axis) the cut still goes through, since a long edge's
// axis value is the same at every scale.
inline constexpr double carving_reach = 0.5;

// The edges the field is built from, in skeleton order: SkeletonField skips edges whose ends are
// missing or the same node.
std::vector<ContourSourceEdge> source_edges(const Skeleton& skeleton);

// Where `edge` of `skeleton` reaches (a carving edge at its reach): outside this box it adds
// nothing to the field.
AxisBox edge_support(const Skeleton& skeleton, const SkeletonEdge& edge);

class SkeletonField {
 public:
  explicit SkeletonField(const Skeleton& skeleton);

  FieldSample sample(glm::dvec2 p) const;
  double value(glm::dvec2 p) const { return sum_values<edge_value>(p); }
  double coarse_value(glm::dvec2 p) const { return sum_values<coarse_edge_value>(p); }

  bool empty() const { return edges_.empty(); }
  // Where the field can be non-zero (the union of the edges' supports).
  glm::dvec2 lower_corner() const { return origin_; }
  glm::dvec2 upper_corner() const { return origin_ + glm::dvec2(columns_, rows_) * cell_size_; }
  double min_weight() const { return min_weight_; }
  double max_weight() const { return max_weight_; }
  // True when no edge reaches p: the field there is exactly 0.
  bool unreachable(glm::dvec2 p) const;

 private:
  int cell_index(glm::dvec2 p) const;
  template <double (*edge_term)(const PreparedEdge&, glm::dvec2)>
  double sum_values(glm::dvec2 p) const {
    const int cell = cell_index(p);
    if (cell < 0) return 0.0;
    double sum = 0.0;
    const std::uint32_t end = cell_starts_[static_cast<std::size_t>(cell) + 1];
    for (std::uint32_t i = cell_starts_[static_cast<std::size_t>(cell)]; i < end; ++i) {
      const std::uint32_t e = cell_edges_[i];
      if (!reaches(e, p)) continue;
      const double term = edge_term(edges_[e], p);
      sum = carves_[e] ? sum - term : sum + term;
    }
    return sum;
  }

  // A query point outside an edge's support box skips the edge without any arithmetic.
  bool reaches(std::uint32_t edge, glm::dvec2 p) const {
    const glm::dvec4& box = support_boxes_[edge];
    return p.x >= box.x && p.y >= box.y && p.x <= box.z && p.y <= box.w;
  }

  std::vector<PreparedEdge> edges_;
  std::vector<bool> carves_;  // per edge: subtract its term
  std::vector<glm::dvec4> support_boxes_;  // lo.x, lo.y, hi.x, hi.y
  glm::dvec2 origin_{0.0};
  double cell_size_ = 1.0;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<std::uint32_t> cell_starts_;  // per cell, into cell_edges_ (size cells + 1)
  std::vector<std::uint32_t> cell_edges_;   // edge indices, ascending within a cell
  double min_weight_ = 0.0;
  double max_weight_ = 0.0;
};

}  // namespace sks::contour
