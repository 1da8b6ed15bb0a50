#pragma once
// Face of systems/contour (tests/house_rules_test.cpp lists it): other capabilities may include it.
// An axis-aligned box in canvas pixels, and the merging of overlapping boxes into disjoint ones:
// the shape of the regions where a skeleton's field changed.

#include <algorithm>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

namespace sks::contour {

struct AxisBox {
  glm::dvec2 lo{0.0};
  glm::dvec2 hi{0.0};

  bool overlaps(const AxisBox& other) const {
    return lo.x <= other.hi.x && other.lo.x <= hi.x && lo.y <= other.hi.y && other.lo.y <= hi.y;
  }
  bool contains(glm::dvec2 p) const { return p.x >= lo.x && p.y >= lo.y && p.x <= hi.x && p.y <= hi.y; }
  AxisBox grown(double by) const { return {lo - by, hi + by}; }
  AxisBox united(const AxisBox& other) const { return {glm::min(lo, other.lo), glm::max(hi, other.hi)}; }
  double area() const { return std::max(0.0, hi.x - lo.x) * std::max(0.0, hi.y - lo.y); }
};

// Unites boxes that overlap, and the boxes those unions then overlap, until none do. The
// result's order follows the first box of each union, so it is the same on every run.
inline std::vector<AxisBox> merge_overlapping(std::vector<AxisBox> boxes) {
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size();) {
        if (boxes[i].overlaps(boxes[j])) {
          boxes[i] = boxes[i].united(boxes[j]);
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        } else {
          ++j;
        }
      }
  }
  return boxes;
}

}  // namespace sks::contour
