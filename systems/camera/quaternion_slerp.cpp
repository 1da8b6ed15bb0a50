#include "systems/camera/quaternion_slerp.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/core/portable_math.hpp"

namespace sks::camera {

namespace {

double dot(const glm::dquat& a, const glm::dquat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

glm::dquat normalised(const glm::dquat& q) {
  const double length = std::sqrt(dot(q, q));
  return length > 0.0 ? glm::dquat(q.w / length, q.x / length, q.y / length, q.z / length) : glm::dquat(1.0, 0.0, 0.0, 0.0);
}

glm::dquat weighted(const glm::dquat& a, double wa, const glm::dquat& b, double wb) {
  return {a.w * wa + b.w * wb, a.x * wa + b.x * wb, a.y * wa + b.y * wb, a.z * wa + b.z * wb};
}

}  // namespace

glm::dquat slerp(const glm::dquat& a_in, const glm::dquat& b_in, double t) {
  const glm::dquat a = normalised(a_in);
  glm::dquat b = normalised(b_in);
  double c = dot(a, b);
  if (c < 0.0) {  // q and -q are the same rotation: go the shorter way
    b = glm::dquat(-b.w, -b.x, -b.y, -b.z);
    c = -c;
  }
  c = std::min(c, 1.0);
  const double s = std::sqrt(1.0 - c * c);
  // Nearly the same rotation: sin(theta) is too small to divide by, and a straight blend is exact enough.
  if (s < 1e-9) return normalised(weighted(a, 1.0 - t, b, t));
  const double theta = portable_atan2(s, c);
  return normalised(weighted(a, portable_sin((1.0 - t) * theta) / s, b, portable_sin(t * theta) / s));
}

glm::dvec3 swing(const glm::dvec3& centre, const glm::dvec3& from, const glm::dvec3& to, double t) {
  const glm::dvec3 a = from - centre, b = to - centre;
  const double ra = std::sqrt(glm::dot(a, a)), rb = std::sqrt(glm::dot(b, b));
  if (ra <= 0.0 || rb <= 0.0) return from + (to - from) * t;
  const glm::dvec3 ua = a / ra, ub = b / rb;
  const double c = glm::dot(ua, ub);
  glm::dvec3 axis = glm::cross(ua, ub);
  double s = std::sqrt(glm::dot(axis, axis));
  const double radius = ra + (rb - ra) * t;
  if (s < 1e-9 && c > 0.0) return centre + (ua + (ub - ua) * t) * radius;  // the same direction
  if (s < 1e-9) {
    axis = glm::dvec3(0.0, 1.0, 0.0);
    s = 0.0;
  } else {
    axis /= s;
  }
  const double angle = portable_atan2(s, c) * t;
  const double ca = portable_cos(angle), sa = portable_sin(angle);
  // Rodrigues about the axis (exact for the opposite case too, where any perpendicular axis is a great circle).
  const glm::dvec3 turned = ua * ca + glm::cross(axis, ua) * sa + axis * (glm::dot(axis, ua) * (1.0 - ca));
  return centre + turned * radius;
}

glm::dvec3 rotate(const glm::dquat& q, const glm::dvec3& v) {
  const glm::dvec3 u(q.x, q.y, q.z);
  const glm::dvec3 t = glm::cross(u, v) * 2.0;
  return v + t * q.w + glm::cross(u, t);
}

double rotation_angle(const glm::dquat& a, const glm::dquat& b) {
  const double c = std::min(1.0, std::fabs(dot(normalised(a), normalised(b))));
  return 2.0 * portable_atan2(std::sqrt(1.0 - c * c), c);
}

}  // namespace sks::camera
