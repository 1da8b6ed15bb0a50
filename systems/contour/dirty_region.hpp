#pragma once
// Where a skeleton's field changed between two ticks: the support boxes of the edges added,
// removed or moved, merged where they overlap. Outside these boxes both fields are sums of the
// same edges, so the iso-line there has not moved.

#include <span>
#include <vector>

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "systems/contour/axis_box.hpp"

namespace sks::contour {

// Disjoint boxes covering the supports of the edges found in one list and not in the other,
// compared by the exact bits of their ends' positions and weights, so any move counts; an edge
// that only changed its place in the list is no change. Past a few dozen changed edges (an undo,
// a whole shape moved) one box around them all comes back: a check there would cost as much as
// extracting the contour afresh.
std::vector<AxisBox> dirty_region(std::span<const ContourSourceEdge> before, std::span<const ContourSourceEdge> after);
std::vector<AxisBox> dirty_region(const Skeleton& before, const Skeleton& after);

}  // namespace sks::contour
