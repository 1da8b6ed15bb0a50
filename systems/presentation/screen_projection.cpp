#include "systems/presentation/screen_projection.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "engine/core/portable_math.hpp"
#include "systems/camera/quaternion_slerp.hpp"

namespace sks::presentation {

namespace {

glm::dquat unit(const glm::quat& q) {
  const glm::dquat d(q);
  const double n = std::sqrt(d.w * d.w + d.x * d.x + d.y * d.y + d.z * d.z);
  return n > 0.0 ? glm::dquat(d.w / n, d.x / n, d.y / n, d.z / n) : glm::dquat(1.0, 0.0, 0.0, 0.0);
}

glm::dvec3 ray_direction_of(const glm::dvec3& right, const glm::dvec3& up, const glm::dvec3& forward, double focal,
                            const glm::dvec2& pixel) {
  const glm::dvec3 d = forward + right * ((pixel.x - 0.5 * canvas_width) / focal) + up * ((0.5 * canvas_height - pixel.y) / focal);
  return d / std::sqrt(glm::dot(d, d));
}

}  // namespace

ScreenProjection::ScreenProjection(const PresentationCamera& camera) {
  const glm::dquat q = unit(camera.orientation);
  eye_ = glm::dvec3(camera.position);
  right_ = camera::rotate(q, {1.0, 0.0, 0.0});
  up_ = camera::rotate(q, {0.0, 1.0, 0.0});
  forward_ = camera::rotate(q, {0.0, 0.0, -1.0});
  const double half = 0.5 * static_cast<double>(camera.yfov);
  focal_ = 0.5 * canvas_height * portable_cos(half) / portable_sin(half);
  znear_ = camera.znear > 0.0f ? camera.znear : 0.1;
}

std::optional<ScreenPoint> ScreenProjection::project(const glm::dvec3& world) const {
  const glm::dvec3 d = world - eye_;
  const double depth = glm::dot(d, forward_);
  if (!(depth >= znear_)) return std::nullopt;
  const double x = glm::dot(d, right_) / depth, y = glm::dot(d, up_) / depth;
  return ScreenPoint{{0.5 * canvas_width + focal_ * x, 0.5 * canvas_height - focal_ * y}, depth};
}

glm::dvec3 ScreenProjection::ray_direction(const glm::dvec2& pixel) const { return ray_direction_of(right_, up_, forward_, focal_, pixel); }

glm::dvec3 ScreenProjection::ray_origin(const glm::dvec2& pixel) const {
  const glm::dvec3 d = ray_direction(pixel);
  return eye_ + d * (znear_ / glm::dot(d, forward_));
}

}  // namespace sks::presentation
