#pragma once
// Face of systems/presentation (tests/house_rules_test.cpp lists it): other capabilities may include it.
// Where world points fall on the 1280x720 canvas for the presentation camera: its view and
// perspective transform (glTF camera conventions: looks down local -z, +y up), in double
// precision with the portable sin and cos, so that what is picked and measured on screen is
// part of the deterministic simulation. Canvas pixels: origin top-left, y down.

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "components/presentation_camera.hpp"

namespace sks::presentation {

inline constexpr double canvas_width = 1280.0;
inline constexpr double canvas_height = 720.0;

struct ScreenPoint {
  glm::dvec2 pixel{0.0};  // canvas pixels
  double depth = 0.0;     // distance in front of the camera along its view axis, metres
};

class ScreenProjection {
 public:
  explicit ScreenProjection(const PresentationCamera& camera);

  // Nothing for a point behind the near plane.
  std::optional<ScreenPoint> project(const glm::dvec3& world) const;
  // The point on the near plane under a canvas pixel, and the unit direction of the ray through it.
  glm::dvec3 ray_origin(const glm::dvec2& pixel) const;
  glm::dvec3 ray_direction(const glm::dvec2& pixel) const;

  // Unit vectors of the camera in world space.
  glm::dvec3 right() const { return right_; }
  glm::dvec3 up() const { return up_; }
  glm::dvec3 forward() const { return forward_; }
  glm::dvec3 eye() const { return eye_; }
  double znear() const { return znear_; }

 private:
  glm::dvec3 eye_, right_, up_, forward_;
  double focal_ = 1.0;  // pixels per unit of tangent: half the canvas height / tan(yfov / 2)
  double znear_ = 0.1;
};

}  // namespace sks::presentation
