#include "systems/structuring/carving.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "systems/structuring/stroke_operator.hpp"
#include "systems/structuring/structuring.hpp"

namespace sks::contour {

ContourNearest nearest_on_contour(const Contour& contour, glm::vec2 p) {
  ContourNearest best;
  for (const ContourLoop& loop : contour.loops)
    for (const glm::vec2 q : loop.points) {
      const float d = glm::distance(p, q);
      if (!best.found || d < best.distance) best = {true, q, d};
    }
  return best;
}

namespace {

float width_past_band(const SkeletonField& shape, const ContourNearest& nearest) {
  const auto heaviest = static_cast<float>(shape.max_weight());
  const auto past_band = nearest.distance - static_cast<float>(posturing_band(shape, glm::dvec2(nearest.point)));
  return std::clamp(past_band, least_carving_width, std::max(least_carving_width, 0.5f * heaviest));
}

}  // namespace

float carving_width(const SkeletonField& shape, const Contour& contour, glm::vec2 p) {
  return width_past_band(shape, nearest_on_contour(contour, p));
}

BranchGesture begin_carving(const SkeletonField& shape, const Contour& contour, glm::vec2 p) {
  BranchGesture g;
  const ContourNearest nearest = nearest_on_contour(contour, p);
  if (!nearest.found) return g;
  const float w0 = width_past_band(shape, nearest);
  g.anchored.push_back({p, w0});
  g.tip = {p, tapered(w0)};
  g.direction = nearest.distance > 0.0f ? (nearest.point - p) / nearest.distance : glm::vec2(1.0f, 0.0f);
  return g;
}

glm::vec2 carving_direction(const BranchGesture& g) {
  if (g.anchored.size() < 2) return g.direction;
  const glm::vec2 along = g.anchored.back().position - g.anchored[g.anchored.size() - 2].position;
  const float length = glm::length(along);
  return length > 0.0f ? along / length : g.direction;
}

}  // namespace sks::contour
