#include "systems/structuring/structuring.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "systems/structuring/egg_guide.hpp"

namespace sks::contour {

namespace {
constexpr int max_walk_steps = 200;
constexpr double walk_tolerance = 1e-4;

// On a symmetry axis the gradient vanishes: probe eight directions and go up the steepest (the
// walk then reverses it to leave the shape by the shortest way).
glm::dvec2 steepest_probe(const SkeletonField& field, glm::dvec2 c, double step) {
  constexpr double r = 0.70710678118654752;  // 1/sqrt(2), written out: no libm in the simulation
  constexpr glm::dvec2 directions[] = {{1, 0}, {r, r}, {0, 1}, {-r, r}, {-1, 0}, {-r, -r}, {0, -1}, {r, -r}};
  glm::dvec2 best = directions[0];
  double lowest = field.value(c + step * best);
  for (const glm::dvec2 d : directions) {
    const double v = field.value(c + step * d);
    if (v < lowest) {
      lowest = v;
      best = d;
    }
  }
  return -best;
}
}  // namespace

double dimension_at(const SkeletonField& field, glm::dvec2 p) {
  if (field.empty()) return 0.0;
  // c_(i+1) = c_i + eps_i * grad F / |grad F|: outward while inside, inward while outside; the
  // step halves each time the walk crosses the contour.
  glm::dvec2 c = p;
  FieldSample s = field.sample(c);
  if (s.value <= 0.0) return 0.0;
  // The first step: a quarter of the largest weight, or twice the Newton estimate of the distance
  // when that is shorter, so a point next to the contour is not walked past it along a curving
  // gradient (at a pinched free end that would measure a far point of the iso-line).
  double step = 0.25 * field.max_weight();
  const double slope = glm::length(s.gradient);
  if (slope > 0.0) step = std::min(step, std::max(2.0 * std::abs(s.value - iso_value) / slope, 1e-3));
  for (int i = 0; i < max_walk_steps && std::abs(s.value - iso_value) > walk_tolerance; ++i) {
    const double g = glm::length(s.gradient);
    const glm::dvec2 uphill = g < 1e-9 * s.value / field.min_weight() ? steepest_probe(field, c, step) : s.gradient / g;
    const glm::dvec2 next = c + (s.value > iso_value ? -step : step) * uphill;
    const FieldSample next_sample = field.sample(next);
    if ((next_sample.value > iso_value) != (s.value > iso_value)) step *= 0.5;
    c = next;
    s = next_sample;
  }
  return glm::length(c - p);
}

glm::vec2 least_change_direction(const SkeletonField& field, glm::vec2 p, glm::vec2 fallback) {
  const FieldSample s = field.sample(glm::dvec2(p));
  const double g = glm::length(s.gradient);
  if (g < 1e-9) return fallback;
  return glm::vec2(-s.gradient / g);
}

float distance_to_half_line(glm::vec2 p, glm::vec2 origin, glm::vec2 direction) {
  const glm::vec2 v = p - origin;
  const float along = glm::dot(v, direction);
  if (along <= 0.0f) return glm::length(v);
  return std::abs(v.x * direction.y - v.y * direction.x);
}

BranchGesture begin_branch(const SkeletonField& shape, glm::vec2 start) {
  BranchGesture g;
  const float w0 = std::max(least_branch_weight, static_cast<float>(dimension_at(shape, glm::dvec2(start))));
  g.anchored.push_back({start, w0});
  g.tip = {start, tapered(w0)};
  g.direction = least_change_direction(shape, start, {1.0f, 0.0f});
  return g;
}

bool follow_tool(BranchGesture& g, glm::vec2 tool) {
  const SkeletonNode& last = g.anchored.back();
  g.tip.position = guided_tip(last.position, g.direction, tool);
  if (distance_to_half_line(g.tip.position, last.position, g.direction) <= last.weight) return false;
  // The tip is anchored where it left the half-line's neighbourhood; a new tip follows.
  g.anchored.push_back(g.tip);
  g.tip.weight = tapered(g.anchored.back().weight);
  return true;
}

void append_branch(const BranchGesture& g, Skeleton& skeleton, std::int32_t rank, bool carves) {
  const auto first = static_cast<std::uint32_t>(skeleton.nodes.size());
  for (const SkeletonNode& n : g.anchored) skeleton.nodes.push_back(n);
  skeleton.nodes.push_back(g.tip);
  const auto count = static_cast<std::uint32_t>(g.anchored.size());
  for (std::uint32_t i = 0; i < count; ++i) skeleton.edges.push_back({first + i, first + i + 1, rank, carves});
}

glm::vec2 next_direction(const Skeleton& base, const BranchGesture& g) {
  // The field of the shape with the anchored chain only: the edge to the tip would pull the
  // gradient towards the tool.
  Skeleton with_chain = base;
  const auto first = static_cast<std::uint32_t>(with_chain.nodes.size());
  for (const SkeletonNode& n : g.anchored) with_chain.nodes.push_back(n);
  for (std::uint32_t i = 0; i + 1 < g.anchored.size(); ++i) with_chain.edges.push_back({first + i, first + i + 1, 0});
  const glm::vec2 along_chain =
      g.anchored.size() >= 2 ? glm::normalize(g.anchored.back().position - g.anchored[g.anchored.size() - 2].position)
                             : g.direction;
  return least_change_direction(SkeletonField(with_chain), g.anchored.back().position, along_chain);
}

}  // namespace sks::contour
