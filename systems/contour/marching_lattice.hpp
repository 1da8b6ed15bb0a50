#pragma once
// The lattice that marching squares walks: field values at the nodes of a square grid, evaluated
// at full cost only in the band around the iso-line F = 1, and each cell's segments linked from
// the edge where the iso-line leaves the inside to the edge where it enters the next cell.
// A lattice can be a block of a larger one: the nodes it shares with it sit at the same points
// and take the same sides, so a check near a change sees what the whole lattice would.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

// Node (i, j) sits at origin + (i, j) * cell.
struct LatticeFrame {
  glm::dvec2 origin{0.0};
  double cell = 1.0;
  int columns = 0;
  int rows = 0;
};

// One cell beyond the field's support on every side, so every loop closes inside it.
LatticeFrame field_lattice_frame(const SkeletonField& field, double cell);

inline constexpr std::uint32_t no_crossing = UINT32_MAX;

// Crossing ids name the lattice's edges: 2*node for the edge to the right of a node, 2*node + 1
// for the edge below it, nodes counted row by row within the block.
class MarchingLattice {
 public:
  // The block of `frame`'s nodes from `first` (even in both axes, so the block shares the whole
  // lattice's pattern of evaluated nodes) spanning `columns` x `rows` nodes.
  MarchingLattice(const SkeletonField& field, const LatticeFrame& frame, glm::ivec2 first, int columns, int rows,
                  bool evaluate_every_node = false);

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  std::size_t edge_count() const { return 2 * values_.size(); }
  glm::dvec2 node_position(int x, int y) const {
    return frame_.origin + glm::dvec2(first_.x + x, first_.y + y) * frame_.cell;
  }
  bool inside(int x, int y) const { return values_[node(x, y)] > 0.0; }
  // Where the iso-line crosses edge `id`, by linear interpolation of the end values.
  glm::dvec2 crossing(std::uint32_t id) const;
  // next[id]: the crossing the iso-line reaches after `id` within a cell, inside on the left;
  // no_crossing where `id` is not crossed or leads out of the block.
  std::vector<std::uint32_t> links() const;

 private:
  std::size_t node(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) + x; }
  double evaluate(int x, int y) const;
  double exact_excess(int x, int y) const { return side_only_[node(x, y)] ? evaluate(x, y) : values_[node(x, y)]; }
  bool side_from_neighbours(int x, int y, double& side) const;
  void fill_values();
  void link_cell(int x, int y, std::vector<std::uint32_t>& next) const;

  const SkeletonField& field_;
  LatticeFrame frame_;
  glm::ivec2 first_{0};
  int columns_ = 0;
  int rows_ = 0;
  bool evaluate_every_node_ = false;
  std::vector<double> values_;  // F - 1, or only its side where side_only_
  std::vector<bool> side_only_;
};

// The closed loops of `next` not yet `visited`, each from its first unvisited crossing in id
// order, as crossing positions; marks what it walks. Walks that do not come back (pieces that
// leave the block) are marked and dropped.
std::vector<std::vector<glm::dvec2>> closed_loops(const MarchingLattice& lattice, const std::vector<std::uint32_t>& next,
                                                  std::vector<bool>& visited);

}  // namespace sks::contour
