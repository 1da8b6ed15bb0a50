#include "systems/render/stroke_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <glm/geometric.hpp>

namespace sks::render {

namespace {

struct Knot {
  glm::vec2 position;
  float radius;
};

// Samples with repeated positions merged (keeping the widest), as the curve needs distinct knots.
std::vector<Knot> distinct_knots(const Stroke& stroke) {
  std::vector<Knot> knots;
  knots.reserve(stroke.points.size());
  for (const StrokePoint& point : stroke.points) {
    const float radius = stroke_radius(stroke, point.pressure);
    if (!knots.empty() && knots.back().position == point.position) {
      knots.back().radius = std::max(knots.back().radius, radius);
      continue;
    }
    knots.push_back({point.position, radius});
  }
  return knots;
}

// Knot spacing of the centripetal parameterisation: the square root of the chord length.
float knot_interval(glm::vec2 a, glm::vec2 b) { return std::max(std::sqrt(glm::distance(a, b)), 1e-3f); }

glm::vec2 lerp_on(glm::vec2 p, glm::vec2 q, float t_p, float t_q, float t) {
  return p * ((t_q - t) / (t_q - t_p)) + q * ((t - t_p) / (t_q - t_p));
}

// Barry and Goldman's pyramid for the span p1..p2 of a Catmull-Rom curve with knots t0 < t1 < t2 < t3.
glm::vec2 catmull_rom(const glm::vec2 (&p)[4], const float (&t)[4], float at) {
  const glm::vec2 a1 = lerp_on(p[0], p[1], t[0], t[1], at);
  const glm::vec2 a2 = lerp_on(p[1], p[2], t[1], t[2], at);
  const glm::vec2 a3 = lerp_on(p[2], p[3], t[2], t[3], at);
  const glm::vec2 b1 = lerp_on(a1, a2, t[0], t[2], at);
  const glm::vec2 b2 = lerp_on(a2, a3, t[1], t[3], at);
  return lerp_on(b1, b2, t[1], t[2], at);
}

// The neighbour before knots[i], mirrored past the ends so the curve starts and ends on the samples.
glm::vec2 knot_or_mirror(const std::vector<Knot>& knots, std::ptrdiff_t i) {
  const auto n = static_cast<std::ptrdiff_t>(knots.size());
  if (i < 0) return 2.0f * knots[0].position - knots[1].position;
  if (i >= n) return 2.0f * knots[static_cast<std::size_t>(n - 1)].position - knots[static_cast<std::size_t>(n - 2)].position;
  return knots[static_cast<std::size_t>(i)].position;
}

void append_span(const std::vector<Knot>& knots, std::size_t span, float max_step, std::vector<CentrePoint>& out) {
  const auto i = static_cast<std::ptrdiff_t>(span);
  const glm::vec2 p[4] = {knot_or_mirror(knots, i - 1), knots[span].position, knots[span + 1].position,
                          knot_or_mirror(knots, i + 2)};
  float t[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (int k = 1; k < 4; ++k) t[k] = t[k - 1] + knot_interval(p[k - 1], p[k]);
  const float length = glm::distance(p[1], p[2]);
  const int steps = std::clamp(static_cast<int>(std::ceil(length / max_step)), 1, 64);
  for (int s = 0; s < steps; ++s) {
    const float u = static_cast<float>(s) / static_cast<float>(steps);
    const float at = t[1] + (t[2] - t[1]) * u;
    const glm::vec2 position = s == 0 ? p[1] : catmull_rom(p, t, at);
    const float radius = knots[span].radius + (knots[span + 1].radius - knots[span].radius) * u;
    out.push_back({position, radius});
  }
}

void append_quad(glm::vec2 start, glm::vec2 end, glm::vec2 radii, glm::vec2 along, float reach,
                 std::vector<ShapeVertex>& out) {
  const glm::vec2 across{-along.y, along.x};
  const glm::vec2 back = start - along * reach;
  const glm::vec2 front = end + along * reach;
  const glm::vec2 corners[4] = {back - across * reach, front - across * reach, front + across * reach,
                                back + across * reach};
  for (const int corner : {0, 1, 2, 0, 2, 3}) out.push_back({corners[corner], start, end, radii});
}

}  // namespace

std::vector<const Stroke*> visible_ink_strokes(const ecs::World& world) {
  const ecs::Pool<Stroke>* pool = world.find_pool<Stroke>();
  if (pool == nullptr) return {};
  std::vector<std::pair<std::tuple<std::uint32_t, ecs::Entity>, const Stroke*>> ordered;
  const std::vector<ecs::Entity>& owners = pool->entities();
  for (std::uint32_t pos = 0; pos < owners.size(); ++pos) {
    const Stroke& stroke = pool->read_at(pos);
    if (stroke.kind == StrokeKind::ink && !stroke.hidden) ordered.push_back({{stroke.sequence, owners[pos]}, &stroke});
  }
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const Stroke*> strokes;
  strokes.reserve(ordered.size());
  for (const auto& entry : ordered) strokes.push_back(entry.second);
  return strokes;
}

std::vector<CentrePoint> smooth_centre_line(const Stroke& stroke, float max_step) {
  const std::vector<Knot> knots = distinct_knots(stroke);
  std::vector<CentrePoint> line;
  if (knots.empty()) return line;
  for (std::size_t span = 0; span + 1 < knots.size(); ++span) append_span(knots, span, max_step, line);
  line.push_back({knots.back().position, knots.back().radius});
  return line;
}

void append_capsule_quads(std::span<const CentrePoint> line, float feather, std::vector<ShapeVertex>& out) {
  if (line.size() == 1) {
    const CentrePoint& dot = line[0];
    append_quad(dot.position, dot.position, {dot.radius, dot.radius}, {1.0f, 0.0f}, dot.radius + feather, out);
    return;
  }
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const CentrePoint& a = line[i];
    const CentrePoint& b = line[i + 1];
    const float length = glm::distance(a.position, b.position);
    const glm::vec2 along = length > 0.0f ? (b.position - a.position) / length : glm::vec2{1.0f, 0.0f};
    append_quad(a.position, b.position, {a.radius, b.radius}, along, std::max(a.radius, b.radius) + feather, out);
  }
}

void append_ring_quad(glm::vec2 centre, float radius, float half_thickness, float feather,
                      std::vector<ShapeVertex>& out) {
  append_quad(centre, centre, {radius, half_thickness}, {1.0f, 0.0f}, radius + half_thickness + feather, out);
}

}  // namespace sks::render
