#pragma once
// The CPU half of stroke rendering, free of GL so it can be tested alone: which strokes are drawn
// and in what order, the smooth centre line through a stroke's samples, and the quads that cover
// each piece of it for the distance-field fragment shader.

#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "components/stroke.hpp"
#include "engine/ecs/world.hpp"

namespace sks::render {

// A point of a stroke's centre line with the stroke's half-width there, in canvas pixels.
struct CentrePoint {
  glm::vec2 position{0.0f};
  float radius = 0.0f;
};

// One vertex of a quad covering a shape; every vertex of a quad carries the whole shape, so the
// fragment shader can measure the distance to it. Capsule: start, end, radii = (start radius,
// end radius). Ring: start = centre, radii = (ring radius, half thickness).
struct ShapeVertex {
  glm::vec2 position{0.0f};  // canvas pixels
  glm::vec2 start{0.0f};
  glm::vec2 end{0.0f};
  glm::vec2 radii{0.0f};
};

// Ink strokes that are not hidden, in ascending `sequence` (ties by entity), whatever the pool's order.
std::vector<const Stroke*> visible_ink_strokes(const ecs::World& world);

// A centripetal Catmull-Rom curve through the samples (it neither overshoots nor loops on
// uneven spacing), subdivided so that no step is longer than `max_step` canvas pixels. The
// radius follows stroke_radius() linearly between samples. Repeated positions are merged;
// a stroke with one distinct position gives one point (a dot); no samples give nothing.
std::vector<CentrePoint> smooth_centre_line(const Stroke& stroke, float max_step = 2.0f);

// Two triangles per piece of the line (one for a single point), each covering the tapered
// capsule of that piece grown by `feather` canvas pixels for the anti-aliased edge.
void append_capsule_quads(std::span<const CentrePoint> line, float feather, std::vector<ShapeVertex>& out);

// Two triangles covering a ring of `radius` and `half_thickness`, grown by `feather`.
void append_ring_quad(glm::vec2 centre, float radius, float half_thickness, float feather,
                      std::vector<ShapeVertex>& out);

}  // namespace sks::render
