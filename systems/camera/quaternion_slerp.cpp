#include "systems/camera/quaternion_slerp.hpp"

#include <algorithm>
#include <cmath>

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

double rotation_angle(const glm::dquat& a, const glm::dquat& b) {
  const double c = std::min(1.0, std::fabs(dot(normalised(a), normalised(b))));
  return 2.0 * portable_atan2(std::sqrt(1.0 - c * c), c);
}

}  // namespace sks::camera
