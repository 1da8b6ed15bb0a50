#include "systems/contour/marching_lattice.hpp"

#include <array>
#include <cmath>
#include <initializer_list>

namespace sks::contour {

namespace {

// Far outside the shape, the iso-line cannot pass between nodes two cells apart: every part is
// at least four cells thick (its radius is at least two cells), so a part between them would
// lift one of them well above the iso-value. Nodes between such neighbours are outside without
// being evaluated. Inside, only nodes between neighbours near a skeleton (F > 2.3: within 0.44
// of the local weight) are taken as inside, since a gap between parts can be thin; the test
// compares with evaluating every node on random skeletons.
constexpr double clear_margin = 0.5;
constexpr double deep_inside_excess = 1.3;

bool deep_inside(std::initializer_list<double> neighbours) {
  for (const double v : neighbours)
    if (!(v > deep_inside_excess)) return false;
  return true;
}

bool clearly_outside(std::initializer_list<double> neighbours) {
  for (const double v : neighbours)
    if (!(v < -clear_margin)) return false;
  return true;
}

// The side that neighbours two cells apart agree on, if they clearly do.
bool side_is_clear(std::initializer_list<double> neighbours, double& side) {
  if (clearly_outside(neighbours)) {
    side = -clear_margin;
    return true;
  }
  if (deep_inside(neighbours)) {
    side = deep_inside_excess;
    return true;
  }
  return false;
}

}  // namespace

LatticeFrame field_lattice_frame(const SkeletonField& field, double cell) {
  LatticeFrame frame;
  frame.cell = cell;
  frame.origin = field.lower_corner() - cell;
  const glm::dvec2 extent = field.upper_corner() + cell - frame.origin;
  frame.columns = static_cast<int>(std::ceil(extent.x / cell)) + 1;
  frame.rows = static_cast<int>(std::ceil(extent.y / cell)) + 1;
  return frame;
}

MarchingLattice::MarchingLattice(const SkeletonField& field, const LatticeFrame& frame, glm::ivec2 first, int columns,
                                 int rows, bool evaluate_every_node)
    : field_(field), frame_(frame), first_(first), columns_(columns), rows_(rows),
      evaluate_every_node_(evaluate_every_node) {
  values_.resize(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
  side_only_.resize(values_.size(), false);
  fill_values();
}

double MarchingLattice::evaluate(int x, int y) const { return field_.coarse_value(node_position(x, y)) - iso_value; }

// Nodes at even coordinates first; the others from them where the side is clear.
bool MarchingLattice::side_from_neighbours(int x, int y, double& side) const {
  if (evaluate_every_node_ || x + 1 >= columns_ || y + 1 >= rows_) return false;
  const auto at = [this](int i, int j) { return values_[node(i, j)]; };
  if (x % 2 == 1 && y % 2 == 1)
    return side_is_clear({at(x - 1, y - 1), at(x + 1, y - 1), at(x - 1, y + 1), at(x + 1, y + 1)}, side);
  if (x % 2 == 1) return side_is_clear({at(x - 1, y), at(x + 1, y)}, side);
  return side_is_clear({at(x, y - 1), at(x, y + 1)}, side);
}

void MarchingLattice::fill_values() {
  for (int y = 0; y < rows_; y += 2)
    for (int x = 0; x < columns_; x += 2) values_[node(x, y)] = evaluate(x, y);
  for (int y = 0; y < rows_; ++y)
    for (int x = y % 2 == 0 ? 1 : 0; x < columns_; x += y % 2 == 0 ? 2 : 1) {
      double side = 0.0;
      const bool inferred = side_from_neighbours(x, y, side);
      values_[node(x, y)] = inferred ? side : evaluate(x, y);
      side_only_[node(x, y)] = inferred;
    }
}

glm::dvec2 MarchingLattice::crossing(std::uint32_t id) const {
  const std::size_t n = id / 2;
  const int x = static_cast<int>(n % static_cast<std::size_t>(columns_));
  const int y = static_cast<int>(n / static_cast<std::size_t>(columns_));
  const int x2 = id % 2 == 0 ? x + 1 : x;
  const int y2 = id % 2 == 0 ? y : y + 1;
  const double f0 = exact_excess(x, y);
  const double f1 = exact_excess(x2, y2);
  const double t = f0 / (f0 - f1);
  return node_position(x, y) + t * (node_position(x2, y2) - node_position(x, y));
}

// Links the segments of cell (x, y): next[leaving] = entering, inside on the left.
void MarchingLattice::link_cell(int x, int y, std::vector<std::uint32_t>& next) const {
  // Corners and the edges between them, walked counter-clockwise in x-right/y-down axes taken
  // as plain coordinates: (x,y) -> (x+1,y) -> (x+1,y+1) -> (x,y+1).
  const std::array<bool, 4> in{inside(x, y), inside(x + 1, y), inside(x + 1, y + 1), inside(x, y + 1)};
  if (in[0] == in[1] && in[1] == in[2] && in[2] == in[3]) return;
  const std::array<std::uint32_t, 4> edge{static_cast<std::uint32_t>(2 * node(x, y)),
                                          static_cast<std::uint32_t>(2 * node(x + 1, y) + 1),
                                          static_cast<std::uint32_t>(2 * node(x, y + 1)),
                                          static_cast<std::uint32_t>(2 * node(x, y) + 1)};
  std::array<std::uint32_t, 2> leaving{no_crossing, no_crossing};  // crossed from inside to outside, in walk order
  std::array<std::uint32_t, 2> entering{no_crossing, no_crossing};
  std::array<int, 2> leaving_at{};
  std::array<int, 2> entering_at{};
  int leaves = 0;
  int enters = 0;
  for (int k = 0; k < 4; ++k) {
    const bool from = in[static_cast<std::size_t>(k)];
    const bool to = in[static_cast<std::size_t>((k + 1) % 4)];
    if (from && !to) {
      leaving_at[static_cast<std::size_t>(leaves)] = k;
      leaving[static_cast<std::size_t>(leaves++)] = edge[static_cast<std::size_t>(k)];
    } else if (!from && to) {
      entering_at[static_cast<std::size_t>(enters)] = k;
      entering[static_cast<std::size_t>(enters++)] = edge[static_cast<std::size_t>(k)];
    }
  }
  if (leaves == 1) {
    next[leaving[0]] = entering[0];
    return;
  }
  // A saddle: with the centre inside, each segment cuts off an outside corner and runs from a
  // leaving edge to the entering edge after it; with the centre outside, it cuts off an inside
  // corner and runs to the entering edge before it.
  const bool centre_inside = field_.coarse_value(node_position(x, y) + 0.5 * frame_.cell) - iso_value > 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    std::size_t pick = 0;
    int best = 5;
    for (std::size_t j = 0; j < 2; ++j) {
      const int ahead = (entering_at[j] - leaving_at[i] + 4) % 4;
      const int distance = centre_inside ? ahead : (4 - ahead) % 4;
      if (distance < best) {
        best = distance;
        pick = j;
      }
    }
    next[leaving[i]] = entering[pick];
  }
}

std::vector<std::uint32_t> MarchingLattice::links() const {
  std::vector<std::uint32_t> next(edge_count(), no_crossing);
  for (int y = 0; y + 1 < rows_; ++y)
    for (int x = 0; x + 1 < columns_; ++x) link_cell(x, y, next);
  return next;
}

std::vector<std::vector<glm::dvec2>> closed_loops(const MarchingLattice& lattice, const std::vector<std::uint32_t>& next,
                                                  std::vector<bool>& visited) {
  std::vector<std::vector<glm::dvec2>> loops;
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
