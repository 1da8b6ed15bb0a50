#include "systems/contour/marching_squares.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace sks::contour {

namespace {

// Grid nodes hold field values; crossings sit on the grid's edges. Edge ids: 2*node for the
// edge to the right of a node, 2*node + 1 for the edge below it.
class Lattice {
 public:
  Lattice(const SkeletonField& field, double cell, bool evaluate_every_node)
      : field_(field), cell_(cell), evaluate_every_node_(evaluate_every_node) {
    origin_ = field.lower_corner() - cell;
    const glm::dvec2 extent = field.upper_corner() + cell - origin_;
    columns_ = static_cast<int>(std::ceil(extent.x / cell)) + 1;
    rows_ = static_cast<int>(std::ceil(extent.y / cell)) + 1;
    values_.resize(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
    side_only_.resize(values_.size(), false);
    fill_values();
  }

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  std::size_t node(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) + x; }
  glm::dvec2 node_position(int x, int y) const { return origin_ + glm::dvec2(x, y) * cell_; }
  double excess(int x, int y) const { return values_[node(x, y)]; }
  bool inside(int x, int y) const { return excess(x, y) > 0.0; }
  double centre_excess(int x, int y) const { return field_.coarse_value(node_position(x, y) + 0.5 * cell_) - iso_value; }

  // Where the iso-line crosses edge `id`, by linear interpolation of the end values.
  glm::dvec2 crossing(std::size_t id) const {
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

 private:
  // Far outside the shape, the iso-line cannot pass between nodes two cells apart: every part is
  // at least four cells thick (its radius is at least two cells), so a part between them would
  // lift one of them well above the iso-value. Nodes between such neighbours are outside without
  // being evaluated. Inside, only nodes between neighbours near a skeleton (F > 2.3: within 0.44
  // of the local weight) are taken as inside, since a gap between parts can be thin; the test
  // compares with evaluating every node on random skeletons.
  static constexpr double clear_margin = 0.5;
  static constexpr double deep_inside_excess = 1.3;

  static bool deep_inside(std::initializer_list<double> neighbours) {
    for (const double v : neighbours)
      if (!(v > deep_inside_excess)) return false;
    return true;
  }

  double evaluate(int x, int y) const {
    const glm::dvec2 p = node_position(x, y);
    return field_.unreachable(p) ? -iso_value : field_.coarse_value(p) - iso_value;
  }

  // A node may hold only its side (see fill_values); the others hold the value itself.
  double exact_excess(int x, int y) const { return side_only_[node(x, y)] ? evaluate(x, y) : excess(x, y); }

  static bool clearly_outside(std::initializer_list<double> neighbours) {
    for (const double v : neighbours)
      if (!(v < -clear_margin)) return false;
    return true;
  }

  // The side that neighbours two cells apart agree on, if they clearly do.
  static bool side_is_clear(std::initializer_list<double> neighbours, double& side) {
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

  // Nodes at even coordinates first; the others from them where the side is clear.
  bool side_from_neighbours(int x, int y, double& side) const {
    if (evaluate_every_node_ || x + 1 >= columns_ || y + 1 >= rows_) return false;
    if (x % 2 == 1 && y % 2 == 1)
      return side_is_clear({excess(x - 1, y - 1), excess(x + 1, y - 1), excess(x - 1, y + 1), excess(x + 1, y + 1)},
                           side);
    if (x % 2 == 1) return side_is_clear({excess(x - 1, y), excess(x + 1, y)}, side);
    return side_is_clear({excess(x, y - 1), excess(x, y + 1)}, side);
  }

  void fill_values() {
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

  const SkeletonField& field_;
  double cell_;
  bool evaluate_every_node_;
  glm::dvec2 origin_{0.0};
  int columns_ = 0;
  int rows_ = 0;
  std::vector<double> values_;
  std::vector<bool> side_only_;
};

constexpr std::size_t no_edge = SIZE_MAX;

// Links the segments of cell (x, y) into `next`: next[start] = end, inside on the left.
void link_cell(const Lattice& lattice, int x, int y, std::vector<std::size_t>& next) {
  // Corners and the edges between them, walked counter-clockwise in x-right/y-down axes taken
  // as plain coordinates: (x,y) -> (x+1,y) -> (x+1,y+1) -> (x,y+1).
  const std::array<bool, 4> in{lattice.inside(x, y), lattice.inside(x + 1, y), lattice.inside(x + 1, y + 1),
                               lattice.inside(x, y + 1)};
  const std::array<std::size_t, 4> edge{2 * lattice.node(x, y), 2 * lattice.node(x + 1, y) + 1,
                                        2 * lattice.node(x, y + 1), 2 * lattice.node(x, y) + 1};
  std::array<std::size_t, 2> leaving{no_edge, no_edge};  // crossed from inside to outside, in walk order
  std::array<std::size_t, 2> entering{no_edge, no_edge};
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
  if (leaves != 2) return;
  // A saddle: with the centre inside, each segment cuts off an outside corner and runs from a
  // leaving edge to the entering edge after it; with the centre outside, it cuts off an inside
  // corner and runs to the entering edge before it.
  const bool centre_inside = lattice.centre_excess(x, y) > 0.0;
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

}  // namespace

std::vector<std::vector<glm::dvec2>> march_squares(const SkeletonField& field, double cell, bool evaluate_every_node) {
  std::vector<std::vector<glm::dvec2>> loops;
  if (field.empty() || !(cell > 0.0)) return loops;
  const Lattice lattice(field, cell, evaluate_every_node);
  std::vector<std::size_t> next(2 * static_cast<std::size_t>(lattice.columns()) * static_cast<std::size_t>(lattice.rows()),
                                no_edge);
  for (int y = 0; y + 1 < lattice.rows(); ++y)
    for (int x = 0; x + 1 < lattice.columns(); ++x) link_cell(lattice, x, y, next);

  std::vector<bool> visited(next.size(), false);
  for (std::size_t start = 0; start < next.size(); ++start) {
    if (next[start] == no_edge || visited[start]) continue;
    std::vector<glm::dvec2> loop;
    std::size_t at = start;
    while (at != no_edge && !visited[at]) {
      visited[at] = true;
      loop.push_back(lattice.crossing(at));
      at = next[at];
    }
    if (at == start && loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace sks::contour
