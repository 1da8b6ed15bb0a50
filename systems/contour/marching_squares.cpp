#include "systems/contour/marching_squares.hpp"

#include "systems/contour/marching_lattice.hpp"

namespace sks::contour {

std::vector<std::vector<glm::dvec2>> march_squares(const SkeletonField& field, double cell, bool evaluate_every_node) {
  std::vector<std::vector<glm::dvec2>> loops;
  if (field.empty() || !(cell > 0.0)) return loops;
  const LatticeFrame frame = field_lattice_frame(field, cell);
  const MarchingLattice lattice(field, frame, {0, 0}, frame.columns, frame.rows, evaluate_every_node);
  const std::vector<std::uint32_t> next = lattice.links();
  std::vector<bool> visited(next.size(), false);
  for (std::uint32_t start = 0; start < next.size(); ++start) {
    if (next[start] == no_crossing || visited[start]) continue;
    std::vector<glm::dvec2> loop;
    std::uint32_t at = start;
    while (at != no_crossing && !visited[at]) {
      visited[at] = true;
      loop.push_back(lattice.crossing(at));
      at = next[at];
    }
    if (at == start && loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace sks::contour
