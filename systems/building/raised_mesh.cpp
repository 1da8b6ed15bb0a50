#include "systems/building/raised_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "engine/core/portable_math.hpp"
#include "systems/building/polygon_triangulation.hpp"

namespace sks::building {

namespace {

constexpr double two_pi = 6.283185307179586476925286766559;

double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double length2 = ab.x * ab.x + ab.y * ab.y;
  const double t = length2 > 0.0 ? std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / length2, 0.0, 1.0) : 0.0;
  const glm::dvec2 d = a + t * ab - p;
  return std::sqrt(d.x * d.x + d.y * d.y);
}

// Douglas-Peucker on points[first, last]: keeps the point farthest from the chord while it lies
// more than `tolerance` off it.
void keep_far_points(const std::vector<glm::dvec2>& points, std::size_t first, std::size_t last, double tolerance,
                     std::vector<bool>& keep) {
  double farthest = 0.0;
  std::size_t at = first;
  for (std::size_t i = first + 1; i < last; ++i)
    if (const double d = distance_to_segment(points[i], points[first], points[last]); d > farthest) farthest = d, at = i;
  if (farthest <= tolerance) return;
  keep[at] = true;
  keep_far_points(points, first, at, tolerance, keep);
  keep_far_points(points, at, last, tolerance, keep);
}

// The loop with the samples it can do without: every sample stays within `tolerance` of the
// outline, so a smooth curve keeps a point every few samples and a corner keeps its own.
std::vector<glm::dvec2> points_of(const ContourLoop& loop, double tolerance) {
  const std::vector<glm::dvec2> all(loop.points.begin(), loop.points.end());
  if (all.size() < 4) return all;
  std::size_t opposite = 0;
  double farthest = 0.0;
  for (std::size_t i = 1; i < all.size(); ++i) {
    const glm::dvec2 d = all[i] - all[0];
    if (d.x * d.x + d.y * d.y > farthest) farthest = d.x * d.x + d.y * d.y, opposite = i;
  }
  std::vector<glm::dvec2> closed = all;
  closed.push_back(all[0]);
  std::vector<bool> keep(closed.size(), false);
  keep[0] = keep[opposite] = true;
  keep_far_points(closed, 0, opposite, tolerance, keep);
  keep_far_points(closed, opposite, closed.size() - 1, tolerance, keep);
  std::vector<glm::dvec2> kept;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (keep[i]) kept.push_back(all[i]);
  return kept.size() >= 3 ? kept : all;
}

bool inside(glm::dvec2 p, const std::vector<glm::dvec2>& loop) {
  bool in = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
    if ((loop[i].y > p.y) != (loop[j].y > p.y) && p.x < (loop[j].x - loop[i].x) * (p.y - loop[i].y) / (loop[j].y - loop[i].y) + loop[i].x)
      in = !in;
  return in;
}

struct Part {
  std::vector<glm::dvec2> outer;
  std::vector<std::vector<glm::dvec2>> holes;
};

// Outer loops of three points or more, each with the holes whose first point lies inside it,
// every loop within a tenth of the sample spacing of the contour.
std::vector<Part> parts_of(const Contour& contour) {
  const double tolerance = 0.1 * contour.spacing;
  std::vector<Part> parts;
  for (const ContourLoop& loop : contour.loops)
    if (!loop.hole && loop.points.size() >= 3) parts.push_back({points_of(loop, tolerance), {}});
  for (const ContourLoop& loop : contour.loops) {
    if (!loop.hole || loop.points.size() < 3) continue;
    for (Part& part : parts)
      if (inside(glm::dvec2(loop.points.front()), part.outer)) {
        part.holes.push_back(points_of(loop, tolerance));
        break;
      }
  }
  return parts;
}

void check(const std::vector<Part>& parts, double metres_per_pixel, double extent, const char* what) {
  if (parts.empty()) throw std::invalid_argument("the shape has no outline of three points or more");
  if (!(metres_per_pixel > 0.0 && std::isfinite(metres_per_pixel))) throw std::invalid_argument("metres per pixel must be above 0");
  if (!(extent > 0.0 && std::isfinite(extent))) throw std::invalid_argument(std::string(what) + " must be above 0");
}

// The area-weighted centroid of the parts (holes taken away), canvas pixels.
glm::dvec2 centroid(const std::vector<Part>& parts) {
  glm::dvec2 sum(0.0);
  double area = 0.0;
  auto add = [&](const std::vector<glm::dvec2>& loop, double sign) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const glm::dvec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      const double c = a.x * b.y - b.x * a.y;
      sum += sign * c * (a + b);
      area += sign * 0.5 * c;
    }
  };
  // Each outline counted with a positive area, each hole with a negative one, however they wind.
  for (const Part& part : parts) {
    add(part.outer, signed_area(part.outer) < 0.0 ? -1.0 : 1.0);
    for (const auto& hole : part.holes) add(hole, signed_area(hole) < 0.0 ? 1.0 : -1.0);
  }
  return std::abs(area) > 0.0 ? sum / (6.0 * area) : parts.front().outer.front();
}

struct Builder {
  RaisedMesh mesh;
  double scale;

  glm::vec3 at(glm::dvec2 canvas, double height) const {
    const glm::dvec2 d = (canvas - mesh.centre_pixels) * scale;
    return {static_cast<float>(d.x), static_cast<float>(height), static_cast<float>(d.y)};
  }
  std::uint32_t vertex(glm::vec3 p, glm::vec3 n) {
    mesh.positions.push_back(p);
    mesh.normals.push_back(n);
    return static_cast<std::uint32_t>(mesh.positions.size() - 1);
  }
  // Two triangles between rows a (below) and b (above), walking one way round: counter-clockwise
  // seen from the side the normals face.
  void band(std::uint32_t a0, std::uint32_t a1, std::uint32_t b0, std::uint32_t b1) {
    mesh.indices.insert(mesh.indices.end(), {a0, b0, b1, a0, b1, a1});
  }
  // A triangle turned to face `up` (+1: up, -1: down).
  void facing(std::uint32_t a, std::uint32_t b, std::uint32_t c, float up) {
    const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    if (n.y * up < 0.0f) std::swap(b, c);
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
  }
};

// One loop's wall: rows of its points from the ground to `height`, normals to the right of the
// walking direction (the contour keeps its inside on the left, so that is away from the material).
void add_wall(Builder& out, const std::vector<glm::dvec2>& loop, double height) {
  const std::size_t n = loop.size();
  const auto first = static_cast<std::uint32_t>(out.mesh.positions.size());
  for (int level = 0; level <= wall_rings; ++level) {
    const double h = height * level / wall_rings;
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec2 t = loop[(i + 1) % n] - loop[(i + n - 1) % n];
      const double length = std::sqrt(t.x * t.x + t.y * t.y);
      const glm::vec3 normal = length > 0.0 ? glm::vec3(static_cast<float>(t.y / length), 0.0f, static_cast<float>(-t.x / length))
                                            : glm::vec3(1.0f, 0.0f, 0.0f);
      out.vertex(out.at(loop[i], h), normal);
    }
  }
  for (int level = 0; level < wall_rings; ++level)
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = first + static_cast<std::uint32_t>(static_cast<std::size_t>(level) * n);
      const auto a0 = row + static_cast<std::uint32_t>(i), a1 = row + static_cast<std::uint32_t>((i + 1) % n);
      out.band(a0, a1, a0 + static_cast<std::uint32_t>(n), a1 + static_cast<std::uint32_t>(n));
    }
}

// The roof at `height` facing up and the floor at the ground facing down, over one part.
void add_roof_and_floor(Builder& out, const Part& part, double height) {
  std::vector<glm::dvec2> all = part.outer;
  for (const auto& hole : part.holes) all.insert(all.end(), hole.begin(), hole.end());
  const std::vector<std::uint32_t> triangles = triangulate(part.outer, part.holes);
  for (const float up : {1.0f, -1.0f}) {
    const auto first = static_cast<std::uint32_t>(out.mesh.positions.size());
    for (const glm::dvec2& p : all) out.vertex(out.at(p, up > 0.0f ? height : 0.0), glm::vec3(0.0f, up, 0.0f));
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
      out.facing(first + triangles[t], first + triangles[t + 1], first + triangles[t + 2], up);
  }
}

}  // namespace

double footprint_area(const Contour& footprint) {
  double area = 0.0;
  for (const Part& part : parts_of(footprint)) {
    area += std::abs(signed_area(part.outer));
    for (const auto& hole : part.holes) area -= std::abs(signed_area(hole));
  }
  return area;
}

glm::dvec2 footprint_centroid(const Contour& footprint) {
  const std::vector<Part> parts = parts_of(footprint);
  if (parts.empty()) throw std::invalid_argument("the shape has no outline of three points or more");
  return centroid(parts);
}

RaisedMesh raise_footprint(const Contour& footprint, double metres_per_pixel, double height_metres) {
  const std::vector<Part> parts = parts_of(footprint);
  check(parts, metres_per_pixel, height_metres, "the height");
  Builder out{{}, metres_per_pixel};
  out.mesh.centre_pixels = centroid(parts);
  for (const Part& part : parts) {
    add_wall(out, part.outer, height_metres);
    for (const auto& hole : part.holes) add_wall(out, hole, height_metres);
  }
  for (const Part& part : parts) add_roof_and_floor(out, part, height_metres);
  return out.mesh;
}

RaisedMesh revolve_profile(const Contour& profile, double metres_per_pixel, int segments) {
  const std::vector<Part> parts = parts_of(profile);
  const Part* widest = parts.empty() ? nullptr : &parts.front();
  for (const Part& part : parts)
    if (std::abs(signed_area(part.outer)) > std::abs(signed_area(widest->outer))) widest = &part;
  double top = 0.0, bottom = 0.0, left = 0.0, right = 0.0;
  if (widest != nullptr) {
    top = bottom = widest->outer.front().y;
    left = right = widest->outer.front().x;
    for (const glm::dvec2& p : widest->outer) {
      top = std::min(top, p.y), bottom = std::max(bottom, p.y);
      left = std::min(left, p.x), right = std::max(right, p.x);
    }
  }
  check(parts, metres_per_pixel, bottom - top, "the profile's height");
  if (segments < 3) throw std::invalid_argument("a round tower needs at least 3 segments");
  const std::vector<glm::dvec2>& loop = widest->outer;
  // The loop's width at canvas height v: from its leftmost to its rightmost crossing of the line.
  auto radius_at = [&](double v) {
    double lo = right, hi = left;
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const glm::dvec2 a = loop[j], b = loop[i];
      if ((a.y > v) == (b.y > v)) continue;
      const double x = a.x + (b.x - a.x) * (v - a.y) / (b.y - a.y);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    return hi > lo ? 0.5 * (hi - lo) * metres_per_pixel : 0.0;
  };
  Builder out{{}, metres_per_pixel};
  out.mesh.centre_pixels = {0.5 * (left + right), bottom};
  const double height = (bottom - top) * metres_per_pixel;
  // Rings from the ground to the top; the end rings take the width half a slice in, where the
  // outline still has some (at its very bottom and top it has none).
  std::vector<double> radius(static_cast<std::size_t>(wall_rings) + 1), level_height(radius.size());
  const double end_inset = 0.5 / static_cast<double>(wall_rings);
  for (std::size_t k = 0; k < radius.size(); ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(wall_rings);
    level_height[k] = f * height;
    radius[k] = radius_at(bottom - std::clamp(f, end_inset, 1.0 - end_inset) * (bottom - top));
  }
  const auto s_count = static_cast<std::size_t>(segments);
  const auto first = static_cast<std::uint32_t>(out.mesh.positions.size());
  for (std::size_t k = 0; k < radius.size(); ++k) {
    const std::size_t below = k == 0 ? 0 : k - 1, above = std::min(k + 1, radius.size() - 1);
    const double slope = (radius[above] - radius[below]) / (level_height[above] - level_height[below]);
    for (std::size_t s = 0; s < s_count; ++s) {
      const double angle = two_pi * static_cast<double>(s) / static_cast<double>(segments);
      const double c = portable_cos(angle), sn = portable_sin(angle);
      const glm::vec3 p(static_cast<float>(radius[k] * c), static_cast<float>(level_height[k]), static_cast<float>(radius[k] * sn));
      out.vertex(p, glm::normalize(glm::vec3(static_cast<float>(c), static_cast<float>(-slope), static_cast<float>(sn))));
    }
  }
  for (std::size_t k = 0; k + 1 < radius.size(); ++k)
    for (std::size_t s = 0; s < s_count; ++s) {
      const auto a0 = first + static_cast<std::uint32_t>(k * s_count + s), a1 = first + static_cast<std::uint32_t>(k * s_count + (s + 1) % s_count);
      out.band(a0, a1, a0 + static_cast<std::uint32_t>(s_count), a1 + static_cast<std::uint32_t>(s_count));
    }
  // Caps on the end rings: the floor at the ground, the top flat.
  for (const bool roof : {false, true}) {
    const std::size_t ring = roof ? radius.size() - 1 : 0;
    const float up = roof ? 1.0f : -1.0f;
    const float h = roof ? static_cast<float>(level_height[ring]) : 0.0f;
    const std::uint32_t centre = out.vertex({0.0f, h, 0.0f}, {0.0f, up, 0.0f});
    for (std::size_t s = 0; s < s_count; ++s) {
      const glm::vec3 p = out.mesh.positions[first + ring * s_count + s];
      out.vertex({p.x, h, p.z}, {0.0f, up, 0.0f});
    }
    for (std::size_t s = 0; s < s_count; ++s)
      out.facing(centre, centre + 1 + static_cast<std::uint32_t>(s), centre + 1 + static_cast<std::uint32_t>((s + 1) % s_count), up);
  }
  return out.mesh;
}

}  // namespace sks::building
