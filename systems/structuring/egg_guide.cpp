#include "systems/structuring/egg_guide.hpp"

#include <glm/geometric.hpp>

namespace sks::contour {

namespace {

constexpr int bisection_steps = 48;  // 2^-48 of the bracket: far below a pixel at any canvas size
constexpr double a = egg_half_length;
constexpr double b = egg_half_width;
constexpr double w = egg_asymmetry;

// Negative inside the egg, positive outside, in the egg's own coordinates.
double egg_equation(glm::dvec2 p) { return p.y * p.y * (a * a + w * w + 2.0 * w * p.x) - b * b * (a * a - p.x * p.x); }

}  // namespace

double egg_radius(glm::dvec2 direction) {
  // The origin is inside the egg and every point at 2a from it is outside (x beyond ±a, or |y|
  // above the width): the ray crosses the egg once in between. Bisection needs no libm.
  const glm::dvec2 origin{egg_ray_origin, 0.0};
  double inside = 0.0;
  double outside = 2.0 * a;
  for (int i = 0; i < bisection_steps; ++i) {
    const double mid = 0.5 * (inside + outside);
    (egg_equation(origin + mid * direction) < 0.0 ? inside : outside) = mid;
  }
  return 0.5 * (inside + outside);
}

glm::vec2 guided_tip(glm::vec2 anchor, glm::vec2 d, glm::vec2 tool) {
  const glm::dvec2 offset = glm::dvec2(tool - anchor);
  const double distance = glm::length(offset);
  if (distance <= 0.0) return anchor;
  const glm::dvec2 along = glm::dvec2(d);
  const glm::dvec2 across{-along.y, along.x};
  const glm::dvec2 local{glm::dot(offset, along) / distance, glm::dot(offset, across) / distance};
  return anchor + glm::vec2(egg_radius(local) * offset);
}

}  // namespace sks::contour
