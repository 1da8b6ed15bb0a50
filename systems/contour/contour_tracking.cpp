#include "systems/contour/contour_tracking.hpp"

#include <cmath>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "systems/contour/dirty_region.hpp"
#include "systems/contour/marching_lattice.hpp"
#include "systems/contour/region_topology.hpp"

namespace sks::contour {

namespace {

// Rim crossings of the tracked contour and of marching squares agree to a fraction of a cell
// (the lattice interpolates linearly); two cells also absorb where the iso-line meets the rim
// at a grazing angle. Two sides of one part are at least four cells apart.
constexpr double rim_tolerance_cells = 2.0;

struct Block {
  glm::ivec2 first{0};
  glm::ivec2 last{0};
};

// A node index within [0, count - 1]; anything else (NaN included) goes to the nearer end.
int node_index(double at, int count) {
  if (!(at > 0.0)) return 0;
  if (!(at < count - 1)) return count - 1;
  return static_cast<int>(at);
}

// The lattice block holding `box` with a cell to spare, so its rim lies where the field did not
// change; it starts on even nodes, as the whole lattice's blocks of evaluated nodes do.
Block block_around(const AxisBox& box, const LatticeFrame& frame) {
  const glm::dvec2 lo = glm::floor((box.lo - frame.origin) / frame.cell) - 1.0;
  const glm::dvec2 hi = glm::ceil((box.hi - frame.origin) / frame.cell) + 1.0;
  Block b;
  b.first = {node_index(lo.x, frame.columns), node_index(lo.y, frame.rows)};
  b.first -= b.first % 2;
  b.last = {node_index(hi.x, frame.columns), node_index(hi.y, frame.rows)};
  return b;
}

// Blocks that overlap are united, so no block's rim runs through another's change.
std::vector<Block> disjoint_blocks(const std::vector<AxisBox>& dirty, const LatticeFrame& frame) {
  std::vector<AxisBox> index_boxes;
  for (const AxisBox& box : dirty) {
    const Block b = block_around(box, frame);
    index_boxes.push_back({glm::dvec2(b.first), glm::dvec2(b.last)});
  }
  std::vector<Block> blocks;
  for (const AxisBox& united : merge_overlapping(std::move(index_boxes)))
    blocks.push_back({glm::ivec2(united.lo), glm::ivec2(united.hi)});
  return blocks;
}

// Tracking can fall behind a thin tip that moves fast and cut across it: the samples stay on the
// iso-line, the chords between them do not, and the rim crossings may not show it yet. A chord
// whose midpoint in `box` lies farther than `tolerance` from the iso-line (first order) fails.
bool chords_follow_iso_line(const SkeletonField& field, const Contour& contour, const AxisBox& box, double tolerance) {
  for (const ContourLoop& loop : contour.loops)
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
      const glm::dvec2 middle = 0.5 * (glm::dvec2(loop.points[i]) + glm::dvec2(loop.points[(i + 1) % loop.points.size()]));
      if (!box.contains(middle)) continue;
      const FieldSample s = field.sample(middle);
      if (!(std::abs(s.value - iso_value) <= tolerance * glm::length(s.gradient))) return false;
    }
  return true;
}

}  // namespace

TrackingOutcome follow_skeleton_change(const SkeletonField& field, std::span<const ContourSourceEdge> before,
                                       std::span<const ContourSourceEdge> after, Contour& contour,
                                       const ExtractionSettings& settings) {
  const auto extract_afresh = [&] {
    contour.loops = extract_contour(field, contour.spacing, settings);
    return TrackingOutcome::extracted_afresh;
  };
  if (field.empty() || contour.loops.empty()) return extract_afresh();
  // Tracking and checking cost less than extracting afresh even when the check covers the whole
  // lattice: a fresh extraction marches over all of it too, and projects more points.
  const LatticeFrame frame = field_lattice_frame(field, lattice_cell(field, settings));
  const std::vector<AxisBox> dirty = dirty_region(before, after);
  track_contour(field, contour, settings);
  for (const AxisBox& box : dirty)
    if (!chords_follow_iso_line(field, contour, box.grown(frame.cell), frame.cell)) return extract_afresh();
  for (const Block& b : disjoint_blocks(dirty, frame)) {
    const RegionTopology found = iso_line_topology(field, frame, b.first, b.last);
    const RegionTopology tracked = contour_topology(contour.loops, found.rim);
    if (!same_topology(tracked, found, rim_tolerance_cells * frame.cell)) return extract_afresh();
  }
  return TrackingOutcome::tracked;
}

}  // namespace sks::contour
