#pragma once
// The visible shape: the closed polylines of the skeleton field's iso-line F = 1, resampled
// by arc length. Outer boundaries have positive signed area in canvas coordinates
// (sum of x_i*y_(i+1) - x_(i+1)*y_i over 2), holes negative.

#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>

#include "components/component_ids.hpp"
#include "components/skeleton.hpp"

namespace sks {

struct ContourLoop {
  std::vector<glm::vec2> points;  // closed: the last point joins the first
  bool hole = false;

  static constexpr auto fields() { return std::make_tuple(&ContourLoop::points, &ContourLoop::hole); }
};

// A skeleton edge by what its field depends on: the positions and weights of its two ends.
struct ContourSourceEdge {
  SkeletonNode a;
  SkeletonNode b;

  static constexpr auto fields() { return std::make_tuple(&ContourSourceEdge::a, &ContourSourceEdge::b); }
};

struct Contour {
  static constexpr std::uint16_t component_id = component_ids::contour;
  static constexpr const char* component_name = "Contour";

  std::vector<ContourLoop> loops;
  float spacing = 2.0f;                  // arc length between samples, pixels
  std::uint32_t skeleton_revision = 0;   // the Skeleton revision this contour was extracted from
  // That skeleton's edges, in its order: the next change is compared with them to find where the
  // field moved, so only there does a tracked contour need its topology checked.
  std::vector<ContourSourceEdge> source_edges;

  static constexpr auto fields() {
    return std::make_tuple(&Contour::loops, &Contour::spacing, &Contour::skeleton_revision, &Contour::source_edges);
  }
};

}  // namespace sks
