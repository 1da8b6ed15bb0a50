#include "systems/contour/marching_squares.hpp"

#include "systems/contour/marching_lattice.hpp"

namespace sks::contour {

std::vector<std::vector<glm::dvec2>> march_squares(const SkeletonField& field, double cell, bool evaluate_every_node) {
  if (field.empty() || !(cell > 0.0)) return {};
  const LatticeFrame frame = field_lattice_frame(field, cell);
  const MarchingLattice lattice(field, frame, {0, 0}, frame.columns, frame.rows, evaluate_every_node);
  const std::vector<std::uint32_t> next = lattice.links();
  std::vector<bool> visited(next.size(), false);
  return closed_loops(lattice, next, visited);
}

}  // namespace sks::contour
