#include "systems/contour/region_topology.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sks::contour {

namespace {

constexpr std::size_t no_partner = SIZE_MAX;

double perimeter(const AxisBox& rim) { return 2.0 * ((rim.hi.x - rim.lo.x) + (rim.hi.y - rim.lo.y)); }

// Distance along the rim of the rim point nearest p: from rim.lo along +x on the edge at lo.y,
// then +y on the edge at hi.x, -x on the edge at hi.y and -y on the edge at lo.x.
double rim_position(const AxisBox& rim, glm::dvec2 p) {
  const double width = rim.hi.x - rim.lo.x;
  const double height = rim.hi.y - rim.lo.y;
  const double x = std::clamp(p.x, rim.lo.x, rim.hi.x);
  const double y = std::clamp(p.y, rim.lo.y, rim.hi.y);
  const double to_lower = std::abs(p.y - rim.lo.y);
  const double to_right = std::abs(p.x - rim.hi.x);
  const double to_upper = std::abs(p.y - rim.hi.y);
  const double to_left = std::abs(p.x - rim.lo.x);
  const double nearest = std::min({to_lower, to_right, to_upper, to_left});
  if (nearest == to_lower) return x - rim.lo.x;
  if (nearest == to_right) return width + (y - rim.lo.y);
  if (nearest == to_upper) return width + height + (rim.hi.x - x);
  return 2.0 * width + height + (rim.hi.y - y);
}

double rim_distance(double a, double b, double around) {
  const double d = std::abs(a - b);
  return std::min(d, around - d);
}

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - b.x * a.y; }

// Adds a piece that comes in at `entry` and leaves at `exit`.
void add_piece(RegionTopology& t, glm::dvec2 entry, glm::dvec2 exit, double twice_area) {
  const std::size_t first = t.crossings.size();
  t.crossings.push_back({entry, rim_position(t.rim, entry), true, first + 1, twice_area});
  t.crossings.push_back({exit, rim_position(t.rim, exit), false, first, twice_area});
}

// Puts the crossings in rim order (ties by the order they were found), keeping partners paired.
void sort_along_rim(RegionTopology& t) {
  std::vector<std::size_t> order(t.crossings.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return t.crossings[a].at < t.crossings[b].at; });
  std::vector<std::size_t> rank(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  std::vector<RimCrossing> sorted;
  sorted.reserve(order.size());
  for (const std::size_t i : order) {
    RimCrossing c = t.crossings[i];
    c.partner = rank[c.partner];
    sorted.push_back(c);
  }
  t.crossings = std::move(sorted);
}

// Liang-Barsky: the part [t0, t1] of segment p -> q inside the closed box.
bool clip_to(const AxisBox& box, glm::dvec2 p, glm::dvec2 q, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const glm::dvec2 d = q - p;
  // Each side keeps the segment where denominator * t <= numerator.
  const auto keep = [&](double denominator, double numerator) {
    if (denominator == 0.0) return numerator >= 0.0;
    const double t = numerator / denominator;
    if (denominator < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    return t0 <= t1;
  };
  return keep(-d.x, p.x - box.lo.x) && keep(d.x, box.hi.x - p.x) && keep(-d.y, p.y - box.lo.y) &&
         keep(d.y, box.hi.y - p.y);
}

double twice_signed_area(const std::vector<glm::dvec2>& points, bool closed) {
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) twice += cross(points[i], points[i + 1]);
  if (closed && points.size() > 1) twice += cross(points.back(), points.front());
  return twice;
}

void clip_loop(RegionTopology& t, const std::vector<glm::vec2>& points, bool hole) {
  const std::size_t n = points.size();
  if (n < 2) return;
  std::vector<bool> inside(n);
  std::size_t outside_at = n;
  for (std::size_t i = 0; i < n; ++i) {
    inside[i] = t.rim.contains(glm::dvec2(points[i]));
    if (!inside[i] && outside_at == n) outside_at = i;
  }
  if (outside_at == n) {
    ++(hole ? t.holes : t.outer_loops);
    return;
  }
  // From a point outside, every entry comes before its exit.
  glm::dvec2 entry{0.0};
  double twice_area = 0.0;
  bool entered = false;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (outside_at + k) % n;
    const std::size_t j = (i + 1) % n;
    const glm::dvec2 p(points[i]);
    const glm::dvec2 q(points[j]);
    if (inside[i] && inside[j]) {
      twice_area += cross(p, q);
      continue;
    }
    double t0 = 0.0;
    double t1 = 1.0;
    const bool crosses = clip_to(t.rim, p, q, t0, t1);
    if (!inside[i] && inside[j]) {
      entry = crosses ? p + t0 * (q - p) : q;
      twice_area = cross(entry, q);
      entered = true;
    } else if (inside[i] && !inside[j]) {
      const glm::dvec2 exit = crosses ? p + t1 * (q - p) : p;
      if (entered) add_piece(t, entry, exit, twice_area + cross(p, exit));
      entered = false;
    } else if (crosses && t0 < t1) {
      const glm::dvec2 in = p + t0 * (q - p);  // a segment cutting across a corner
      const glm::dvec2 out = p + t1 * (q - p);
      add_piece(t, in, out, cross(in, out));
    }
  }
}

// For each crossing of `t`, whether `other` has one in the same direction within `tolerance`
// along the rim, each being the other's nearest.
std::vector<bool> counterparts(const RegionTopology& t, const RegionTopology& other, double tolerance) {
  const double around = perimeter(t.rim);
  const auto nearest = [&](const RimCrossing& c, const RegionTopology& in) {
    std::size_t best = no_partner;
    double best_distance = tolerance;
    for (std::size_t k = 0; k < in.crossings.size(); ++k) {
      const double d = rim_distance(c.at, in.crossings[k].at, around);
      if (in.crossings[k].entering == c.entering && d < best_distance) {
        best = k;
        best_distance = d;
      }
    }
    return best;
  };
  std::vector<bool> found(t.crossings.size(), false);
  for (std::size_t i = 0; i < t.crossings.size(); ++i) {
    const std::size_t k = nearest(t.crossings[i], other);
    found[i] = k != no_partner && nearest(other.crossings[k], t) == i;
  }
  return found;
}

// Drops one pair of neighbouring crossings closer than `tolerance` that have no counterparts,
// joining the pieces they ended by the short stretch of rim between them; false when there is
// none. Crossings with counterparts stay, however close: both sides saw them.
bool drop_grazing_pair(RegionTopology& t, std::vector<bool>& has_counterpart, double tolerance) {
  const std::size_t n = t.crossings.size();
  const double around = perimeter(t.rim);
  for (std::size_t i = 0; i < n && n >= 2; ++i) {
    const std::size_t j = (i + 1) % n;
    const RimCrossing& a = t.crossings[i];
    const RimCrossing& b = t.crossings[j];
    if (has_counterpart[i] || has_counterpart[j] || a.entering == b.entering ||
        rim_distance(a.at, b.at, around) >= tolerance)
      continue;
    const RimCrossing& exit = a.entering ? b : a;
    const RimCrossing& entry = a.entering ? a : b;
    // The iso-line leaves at `exit` and comes straight back in at `entry`.
    const double joined = exit.piece_twice_area + cross(exit.point, entry.point) + entry.piece_twice_area;
    if (a.partner == j) {
      const double closed = exit.piece_twice_area + cross(exit.point, entry.point);
      if (std::abs(closed) >= 2.0 * tolerance * tolerance) ++(closed < 0.0 ? t.holes : t.outer_loops);
    } else {
      RimCrossing& from = t.crossings[exit.partner];
      RimCrossing& to = t.crossings[entry.partner];
      from.partner = entry.partner;
      to.partner = exit.partner;
      from.piece_twice_area = joined;
      to.piece_twice_area = joined;
    }
    std::vector<std::size_t> new_index(n, no_partner);
    std::vector<RimCrossing> kept;
    std::vector<bool> kept_counterparts;
    for (std::size_t k = 0; k < n; ++k)
      if (k != i && k != j) {
        new_index[k] = kept.size();
        kept.push_back(t.crossings[k]);
        kept_counterparts.push_back(has_counterpart[k]);
      }
    for (RimCrossing& c : kept) c.partner = new_index[c.partner];
    t.crossings = std::move(kept);
    has_counterpart = std::move(kept_counterparts);
    return true;
  }
  return false;
}

}  // namespace

RegionTopology iso_line_topology(const SkeletonField& field, const LatticeFrame& frame, glm::ivec2 first,
                                 glm::ivec2 last) {
  const int columns = last.x - first.x + 1;
  const int rows = last.y - first.y + 1;
  const MarchingLattice lattice(field, frame, first, columns, rows);
  RegionTopology t;
  t.rim = {lattice.node_position(0, 0), lattice.node_position(columns - 1, rows - 1)};
  const std::vector<std::uint32_t> next = lattice.links();
  std::vector<bool> reached(next.size(), false);
  for (const std::uint32_t to : next)
    if (to != no_crossing) reached[to] = true;
  std::vector<bool> visited(next.size(), false);
  // Pieces that come in through the rim start at a crossing that no cell leads to.
  for (std::uint32_t start = 0; start < next.size(); ++start) {
    if (next[start] == no_crossing || reached[start]) continue;
    std::vector<glm::dvec2> piece;
    std::uint32_t at = start;
    while (next[at] != no_crossing && !visited[at]) {
      visited[at] = true;
      piece.push_back(lattice.crossing(at));
      at = next[at];
    }
    visited[at] = true;
    piece.push_back(lattice.crossing(at));
    add_piece(t, piece.front(), piece.back(), twice_signed_area(piece, false));
  }
  for (const std::vector<glm::dvec2>& loop : closed_loops(lattice, next, visited))
    ++(twice_signed_area(loop, true) < 0.0 ? t.holes : t.outer_loops);
  sort_along_rim(t);
  return t;
}

RegionTopology contour_topology(std::span<const ContourLoop> loops, const AxisBox& rim) {
  RegionTopology t;
  t.rim = rim;
  for (const ContourLoop& loop : loops) clip_loop(t, loop.points, loop.hole);
  sort_along_rim(t);
  return t;
}

bool same_topology(RegionTopology a, RegionTopology b, double tolerance) {
  std::vector<bool> a_seen_by_b = counterparts(a, b, tolerance);
  std::vector<bool> b_seen_by_a = counterparts(b, a, tolerance);
  while (drop_grazing_pair(a, a_seen_by_b, tolerance)) {
  }
  while (drop_grazing_pair(b, b_seen_by_a, tolerance)) {
  }
  if (a.outer_loops != b.outer_loops || a.holes != b.holes) return false;
  const std::size_t n = a.crossings.size();
  if (b.crossings.size() != n) return false;
  if (n == 0) return true;
  // Crossings near the rim's starting corner may sort first in one and last in the other.
  const double around = perimeter(a.rim);
  for (std::size_t shift = 0; shift < n; ++shift) {
    bool matches = true;
    for (std::size_t k = 0; k < n && matches; ++k) {
      const RimCrossing& x = a.crossings[k];
      const RimCrossing& y = b.crossings[(k + shift) % n];
      matches = x.entering == y.entering && rim_distance(x.at, y.at, around) < tolerance &&
                y.partner == (x.partner + shift) % n;
    }
    if (matches) return true;
  }
  return false;
}

}  // namespace sks::contour
