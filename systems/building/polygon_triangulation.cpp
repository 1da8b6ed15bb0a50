#include "systems/building/polygon_triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sks::building {

namespace {

struct Point {
  glm::dvec2 at;
  std::uint32_t index;  // into outer, then the holes
};

double cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// Proper crossing of segments ab and cd (touching at an end does not count).
bool crosses(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

bool crosses_any(glm::dvec2 a, glm::dvec2 b, const std::vector<std::vector<Point>>& rings) {
  for (const std::vector<Point>& ring : rings)
    for (std::size_t i = 0; i < ring.size(); ++i)
      if (crosses(a, b, ring[i].at, ring[(i + 1) % ring.size()].at)) return true;
  return false;
}

// The polygon with `hole` joined in: from the hole's rightmost point to the nearest outer point the
// bridge can reach without crossing an edge, round the hole, and back.
void bridge(std::vector<Point>& polygon, const std::vector<Point>& hole, const std::vector<std::vector<Point>>& all) {
  std::size_t from = 0;
  for (std::size_t i = 1; i < hole.size(); ++i)
    if (hole[i].at.x > hole[from].at.x) from = i;
  std::vector<std::size_t> order(polygon.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const glm::dvec2 m = hole[from].at;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const glm::dvec2 da = polygon[a].at - m, db = polygon[b].at - m;
    return da.x * da.x + da.y * da.y < db.x * db.x + db.y * db.y;
  });
  std::vector<std::vector<Point>> rings = all;
  rings.push_back(polygon);
  std::size_t to = order.front();
  for (const std::size_t candidate : order)
    if (!crosses_any(m, polygon[candidate].at, rings)) {
      to = candidate;
      break;
    }
  std::vector<Point> joined(polygon.begin(), polygon.begin() + static_cast<std::ptrdiff_t>(to) + 1);
  for (std::size_t k = 0; k <= hole.size(); ++k) joined.push_back(hole[(from + k) % hole.size()]);
  joined.push_back(polygon[to]);
  joined.insert(joined.end(), polygon.begin() + static_cast<std::ptrdiff_t>(to) + 1, polygon.end());
  polygon = std::move(joined);
}

bool inside_triangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return cross(a, b, p) > 0.0 && cross(b, c, p) > 0.0 && cross(c, a, p) > 0.0;
}

bool is_ear(const std::vector<Point>& p, const std::vector<std::size_t>& left, std::size_t k) {
  const std::size_t n = left.size();
  const glm::dvec2 a = p[left[(k + n - 1) % n]].at, b = p[left[k]].at, c = p[left[(k + 1) % n]].at;
  if (cross(a, b, c) <= 0.0) return false;
  for (std::size_t j = 0; j < n; ++j) {
    if (j == k || j == (k + 1) % n || j == (k + n - 1) % n) continue;
    const glm::dvec2 q = p[left[j]].at;
    if (q == a || q == b || q == c) continue;  // a bridge's two copies of one point
    if (inside_triangle(q, a, b, c)) return false;
  }
  return true;
}

}  // namespace

double signed_area(const std::vector<glm::dvec2>& loop) {
  double twice = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const glm::dvec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice;
}

std::vector<std::uint32_t> triangulate(const std::vector<glm::dvec2>& outer, const std::vector<std::vector<glm::dvec2>>& holes) {
  std::vector<std::uint32_t> out;
  if (outer.size() < 3) return out;
  // Ears are found counter-clockwise; a clockwise outer is walked the other way and its triangles
  // turned back at the end.
  const bool clockwise = signed_area(outer) < 0.0;
  auto ring_of = [&](const std::vector<glm::dvec2>& loop, std::uint32_t first, bool reverse) {
    std::vector<Point> ring;
    for (std::size_t i = 0; i < loop.size(); ++i) ring.push_back({loop[i], first + static_cast<std::uint32_t>(i)});
    if (reverse) std::reverse(ring.begin(), ring.end());
    return ring;
  };
  std::vector<Point> polygon = ring_of(outer, 0, clockwise);
  std::uint32_t next = static_cast<std::uint32_t>(outer.size());
  std::vector<std::vector<Point>> hole_rings;
  for (const std::vector<glm::dvec2>& hole : holes) {
    // The outer is walked counter-clockwise, so a hole clockwise.
    if (hole.size() >= 3) hole_rings.push_back(ring_of(hole, next, signed_area(hole) > 0.0));
    next += static_cast<std::uint32_t>(hole.size());
  }
  // Holes further right first, so a later bridge never has to cross an earlier one's far side.
  std::sort(hole_rings.begin(), hole_rings.end(), [](const std::vector<Point>& a, const std::vector<Point>& b) {
    auto right = [](const std::vector<Point>& r) {
      double x = -std::numeric_limits<double>::infinity();
      for (const Point& p : r) x = std::max(x, p.at.x);
      return x;
    };
    return right(a) > right(b);
  });
  for (std::size_t h = 0; h < hole_rings.size(); ++h) {
    std::vector<std::vector<Point>> others(hole_rings.begin() + static_cast<std::ptrdiff_t>(h) + 1, hole_rings.end());
    bridge(polygon, hole_rings[h], others);
  }
  std::vector<std::size_t> left(polygon.size());
  std::iota(left.begin(), left.end(), std::size_t{0});
  std::size_t k = 0, misses = 0;
  while (left.size() > 3) {
    if (is_ear(polygon, left, k)) {
      const std::size_t n = left.size();
      out.insert(out.end(), {polygon[left[(k + n - 1) % n]].index, polygon[left[k]].index, polygon[left[(k + 1) % n]].index});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
      k %= left.size();
      misses = 0;
    } else {
      k = (k + 1) % left.size();
      // No ear in a whole round (rounding on nearly straight runs): the corner at hand goes, so
      // clipping always ends.
      if (++misses > left.size()) {
        const std::size_t n = left.size();
        out.insert(out.end(), {polygon[left[(k + n - 1) % n]].index, polygon[left[k]].index, polygon[left[(k + 1) % n]].index});
        left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
        k %= left.size();
        misses = 0;
      }
    }
  }
  out.insert(out.end(), {polygon[left[0]].index, polygon[left[1]].index, polygon[left[2]].index});
  if (clockwise)
    for (std::size_t t = 0; t + 2 < out.size(); t += 3) std::swap(out[t + 1], out[t + 2]);
  return out;
}

}  // namespace sks::building
