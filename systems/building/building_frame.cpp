#include "systems/building/building_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace sks::building {

namespace {

// The unit eigenvector of the larger eigenvalue of [[xx, xz], [xz, zz]]; +x for a round footprint.
glm::dvec3 principal_direction(double xx, double xz, double zz) {
  const double half_gap = 0.5 * (xx - zz);
  const double larger = 0.5 * (xx + zz) + std::sqrt(half_gap * half_gap + xz * xz);
  // Two forms of the same eigenvector; the one with the longer unnormalised vector is the stable one.
  const glm::dvec3 a{xz, 0.0, larger - xx}, b{larger - zz, 0.0, xz};
  const glm::dvec3 v = glm::dot(a, a) >= glm::dot(b, b) ? a : b;
  const double length = std::sqrt(glm::dot(v, v));
  if (!(length > 1e-12 * (std::fabs(xx) + std::fabs(zz)))) return {1.0, 0.0, 0.0};
  glm::dvec3 axis = v / length;
  if (axis.x < 0.0 || (axis.x == 0.0 && axis.z < 0.0)) axis = -axis;  // one sign, whatever the vertex order
  return axis;
}

}  // namespace

BuildingFrame fit_building_frame(std::span<const glm::vec3> positions) {
  BuildingFrame frame;
  if (positions.empty()) return frame;
  glm::dvec3 mean{0.0};
  for (const glm::vec3& p : positions) mean += glm::dvec3(p);
  mean /= static_cast<double>(positions.size());
  double xx = 0.0, xz = 0.0, zz = 0.0;
  for (const glm::vec3& p : positions) {
    const double dx = p.x - mean.x, dz = p.z - mean.z;
    xx += dx * dx;
    xz += dx * dz;
    zz += dz * dz;
  }
  frame.across = principal_direction(xx, xz, zz);
  frame.depth = glm::cross(frame.across, frame.up);
  double lo_a = std::numeric_limits<double>::infinity(), hi_a = -lo_a, lo_d = lo_a, hi_d = -lo_a, lo_y = lo_a, hi_y = -lo_a;
  for (const glm::vec3& p : positions) {
    const glm::dvec3 q(p);
    const double a = glm::dot(q, frame.across), d = glm::dot(q, frame.depth);
    lo_a = std::min(lo_a, a);
    hi_a = std::max(hi_a, a);
    lo_d = std::min(lo_d, d);
    hi_d = std::max(hi_d, d);
    lo_y = std::min(lo_y, q.y);
    hi_y = std::max(hi_y, q.y);
  }
  frame.base = frame.across * (0.5 * (lo_a + hi_a)) + frame.depth * (0.5 * (lo_d + hi_d)) + glm::dvec3(0.0, lo_y, 0.0);
  frame.height = hi_y - lo_y;
  frame.half_across = 0.5 * (hi_a - lo_a);
  frame.half_depth = 0.5 * (hi_d - lo_d);
  return frame;
}

FramePoint to_frame(const BuildingFrame& frame, const glm::dvec3& p) {
  const glm::dvec3 d = p - frame.base;
  return {glm::dot(d, frame.across), frame.height > 0.0 ? glm::dot(d, frame.up) / frame.height : 0.0, glm::dot(d, frame.depth)};
}

}  // namespace sks::building
