#pragma once
// How the iso-line is joined up inside a box: the points where it crosses the box's rim, which
// two of them each piece inside the box links, and how many loops lie wholly inside (outer
// boundaries and holes apart). Where a skeleton changed only inside a box, the iso-line outside
// did not move, so two contours with the same structure inside have the same loops: a tracked
// contour whose structure matches marching squares' has kept its topology.

#include <cstddef>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "components/contour.hpp"
#include "systems/contour/axis_box.hpp"
#include "systems/contour/marching_lattice.hpp"

namespace sks::contour {

struct RimCrossing {
  glm::dvec2 point{0.0};
  double at = 0.0;          // distance along the rim from rim.lo, first along +x
  bool entering = false;    // the iso-line comes into the box here (inside on its left)
  std::size_t partner = 0;  // the crossing at the other end of its piece inside the box
  // Twice the signed area that the piece's polyline adds up (sum of x_i y_(i+1) - x_(i+1) y_i),
  // so a piece that closes on itself once a grazing pair is dropped counts as the loop it is.
  double piece_twice_area = 0.0;
};

struct RegionTopology {
  AxisBox rim;
  std::vector<RimCrossing> crossings;  // in order of `at`
  int outer_loops = 0;                 // loops wholly inside the box
  int holes = 0;
};

// Marching squares over the block of `frame`'s nodes from `first` (even in both axes) to `last`.
RegionTopology iso_line_topology(const SkeletonField& field, const LatticeFrame& frame, glm::ivec2 first,
                                 glm::ivec2 last);

// The same for contour loops, clipped to `rim`.
RegionTopology contour_topology(std::span<const ContourLoop> loops, const AxisBox& rim);

// True when both hold as many whole loops and join the same rim points, within `tolerance`
// pixels along the rim. Where the iso-line grazes the rim, one may see two crossings and the
// other none, though both describe the same contour: neighbouring crossings closer than
// `tolerance` that the other side lacks are first dropped in pairs, their pieces joined. A piece
// that this closes on itself counts as a whole loop unless it encloses less than a tolerance
// squared.
bool same_topology(RegionTopology a, RegionTopology b, double tolerance);

}  // namespace sks::contour
