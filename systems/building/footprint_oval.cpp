#include "systems/building/footprint_oval.hpp"

#include "systems/contour/skeleton_field.hpp"

namespace sks::building {

namespace {

// The studio's oval (systems/studio/initial_shape.hpp): one segment along x, both nodes of one radius.
Skeleton oval(glm::dvec2 at, double half_segment, double radius) {
  Skeleton s;
  const auto w = static_cast<float>(radius);
  s.nodes = {{glm::vec2(at - glm::dvec2(half_segment, 0.0)), w}, {glm::vec2(at + glm::dvec2(half_segment, 0.0)), w}};
  s.edges = {{0, 1, 0}};
  s.revision = 1;
  return s;
}

// Steps of each bisection: the bracket cut to 2^-24 of itself, finer than a float canvas position.
// The solves nest (a radius, each with its segment, each with its reaches), so this is paid cubed
// in the tick the first touch places the oval.
constexpr int bisection_steps = 24;

// Bisection for the x in [low, high] where a rising `f` reaches `target`.
template <class F>
double solve_rising(F&& f, double target, double low, double high) {
  for (int i = 0; i < bisection_steps; ++i) {
    const double middle = 0.5 * (low + high);
    (f(middle) < target ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

// How far from the oval's middle its contour (F = 1) lies along a unit direction.
double reach(const Skeleton& s, glm::dvec2 middle, glm::dvec2 direction, double limit) {
  const contour::SkeletonField field(s);
  return solve_rising([&](double t) { return -field.value(middle + direction * t); }, -1.0, 0.0, limit);
}

}  // namespace

Skeleton oval_spanning(glm::dvec2 at, double length, double width) {
  const double half_length = 0.5 * length, half_width = 0.5 * width;
  const auto segment_for = [&](double radius) {
    return solve_rising([&](double half) { return reach(oval(at, half, radius), at, {1.0, 0.0}, 4.0 * length); }, half_length,
                        0.5, half_length);
  };
  const double radius = solve_rising([&](double r) { return reach(oval(at, segment_for(r), r), at, {0.0, 1.0}, 4.0 * width); },
                                     half_width, 0.25 * half_width, 4.0 * half_width);
  return oval(at, segment_for(radius), radius);
}

}  // namespace sks::building
