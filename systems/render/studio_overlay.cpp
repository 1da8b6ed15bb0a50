#include "systems/render/studio_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "components/contour.hpp"
#include "components/contour_reading.hpp"
#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"
#include "components/studio_view.hpp"
#include "components/tool.hpp"
#include "systems/render/label_placement.hpp"
#include "systems/render/stroke_font.hpp"

namespace sks::render {

namespace {

constexpr std::size_t rank_colour_count = sizeof(style::rank_colours) / sizeof(style::rank_colours[0]);

// The batch's vertices; the reference lasts only until the next call, which may add a batch.
std::vector<ShapeVertex>& batch_for(std::vector<OverlayBatch>& batches, bool rings, style::Rgba colour) {
  for (OverlayBatch& b : batches)
    if (b.rings == rings && b.colour.r == colour.r && b.colour.g == colour.g && b.colour.b == colour.b && b.colour.a == colour.a)
      return b.vertices;
  batches.push_back({rings, colour, {}});
  return batches.back().vertices;
}

style::Rgba opaque(style::Rgb c) { return {c.r, c.g, c.b, 1.0f}; }

std::string rounded(float value) { return std::to_string(static_cast<long>(std::lround(value))); }

// A label where `labels` finds room for it (none overlaps another), or nowhere.
void append_label(LabelPlacer& labels, const std::string& text, glm::vec2 preferred, glm::vec2 anchor, float height, float half_width,
                  float feather, std::vector<ShapeVertex>& out) {
  const glm::vec2 size{text_width(text, height), 1.2f * height};
  if (const std::optional<glm::vec2> corner = labels.place(preferred, size, anchor))
    append_text(text, *corner, height, half_width, feather, out);
}

void append_skeleton(const Skeleton& skeleton, float feather, LabelPlacer& labels, std::vector<OverlayBatch>& batches) {
  std::int32_t top_rank = 0;
  for (std::size_t i = 0; i < skeleton.edges.size(); ++i)
    top_rank = i == 0 ? skeleton.edges[i].rank : std::max(top_rank, skeleton.edges[i].rank);
  for (const SkeletonEdge& e : skeleton.edges) {
    if (e.a >= skeleton.nodes.size() || e.b >= skeleton.nodes.size()) continue;
    const auto level = static_cast<std::size_t>(std::clamp(top_rank - e.rank, 0, static_cast<int>(rank_colour_count) - 1));
    std::vector<ShapeVertex>& out = batch_for(batches, false, opaque(e.carves ? style::carving_edge : style::rank_colours[level]));
    const glm::vec2 a = skeleton.nodes[e.a].position;
    const glm::vec2 b = skeleton.nodes[e.b].position;
    const CentrePoint line[] = {{a, style::skeleton_half_width}, {b, style::skeleton_half_width}};
    append_capsule_quads(line, feather, out);
    append_label(labels, "r" + std::to_string(e.rank), 0.5f * (a + b) + glm::vec2(4.0f, 4.0f), 0.5f * (a + b), style::label_height,
                 0.6f, feather, out);
  }
  for (const SkeletonNode& n : skeleton.nodes) append_ring_quad(n.position, n.weight, 0.6f, feather, batch_for(batches, true, style::node_disc));
  std::vector<ShapeVertex>& nodes = batch_for(batches, false, opaque(style::rank_colours[0]));
  for (const SkeletonNode& n : skeleton.nodes) {
    const CentrePoint dot[] = {{n.position, 2.5f}};
    append_capsule_quads(dot, feather, nodes);
    append_label(labels, rounded(n.weight), n.position + glm::vec2(5.0f, -16.0f), n.position, style::label_height, 0.6f, feather, nodes);
  }
}

style::Rgb codon_colour(const CurvatureCodon& e) {
  if (e.maximum) return e.curvature > 0.0 ? style::codon_convex_maximum : style::codon_concave_maximum;
  return e.curvature > 0.0 ? style::codon_convex_minimum : style::codon_concave_minimum;
}

// Outward is to the right of the walking direction: loops keep their inside on the left.
glm::vec2 outward_normal(const std::vector<glm::vec2>& points, std::size_t i) {
  const std::size_t n = points.size();
  const glm::vec2 t = points[(i + 1) % n] - points[(i + n - 1) % n];
  const float length = glm::length(t);
  return length > 0.0f ? glm::vec2(t.y, -t.x) / length : glm::vec2(0.0f, -1.0f);
}

// A loop's word from `origin`, wrapped at the canvas's right margin; returns where the next one
// starts. Its codons are placed first, so the labels keep off them.
glm::vec2 append_wrapped_word(const std::string& word, glm::vec2 origin, float feather, LabelPlacer& labels, std::vector<ShapeVertex>& out) {
  constexpr float right_margin = 1260.0f;
  const float line_step = 1.6f * style::word_height;
  const float space = style::word_height * glyph_advance;
  glm::vec2 at = origin;
  for (std::size_t start = 0; start < word.size();) {
    const std::size_t end = std::min(word.find(' ', start), word.size());
    const std::string codon = word.substr(start, end - start);
    const float width = text_width(codon, style::word_height);
    if (at.x > origin.x && at.x + width > right_margin) at = {origin.x, at.y + line_step};
    labels.place(at, {width, 1.2f * style::word_height}, at);
    append_text(codon, at, style::word_height, 1.0f, feather, out);
    at.x += width + space;
    start = end + 1;
  }
  return {origin.x, at.y + line_step};
}

// A loop's word: its codons in order along it.
std::string word_of(const LoopReading& loop) {
  std::string word;
  for (const CurvatureCodon& c : loop.codons) word += (word.empty() ? "" : " ") + codon_name(c);
  return word;
}

// Each loop's word (Leyton's codons in order), from the top-left below the window's first HUD row
// (the studio's tool legend).
void append_words(const Contour& contour, const ContourReading& reading, float feather, LabelPlacer& labels, std::vector<OverlayBatch>& batches) {
  glm::vec2 word_origin{20.0f, style::hud_margin + 1.2f * style::hud_text_height + 2.0f * style::hud_padding + 20.0f};
  for (std::size_t i = 0; i < contour.loops.size() && i < reading.loops.size(); ++i)
    if (contour.loops[i].points.size() >= 3)
      word_origin = append_wrapped_word(word_of(reading.loops[i]), word_origin, feather, labels, batch_for(batches, false, opaque(style::ink)));
}

// The curvature extrema on the contour, each with its codon.
void append_codons(const Contour& contour, const ContourReading& reading, float feather, LabelPlacer& labels, std::vector<OverlayBatch>& batches) {
  for (std::size_t i = 0; i < contour.loops.size() && i < reading.loops.size(); ++i) {
    const ContourLoop& loop = contour.loops[i];
    for (const CurvatureCodon& e : reading.loops[i].codons) {
      if (e.index >= loop.points.size()) continue;
      std::vector<ShapeVertex>& out = batch_for(batches, false, opaque(codon_colour(e)));
      const glm::vec2 p = loop.points[e.index];
      const CentrePoint dot[] = {{p, 4.0f}};
      append_capsule_quads(dot, feather, out);
      const std::string codon = codon_name(e);
      const glm::vec2 centre = p + 16.0f * outward_normal(loop.points, e.index);
      const glm::vec2 corner = centre - 0.5f * glm::vec2(text_width(codon, style::label_height), style::label_height);
      append_label(labels, codon, corner, p, style::label_height, 0.7f, feather, out);
    }
  }
}

// The tool's circle: the radius a structuring stroke draws (or would start) with, in blue; a cut's,
// in red; or where a posturing stroke would grab the contour.
void append_tool(const Tool& tool, float feather, std::vector<OverlayBatch>& batches) {
  if (tool.op() == StrokeOperator::structuring && tool.radius > 0.0f)
    append_ring_quad(tool.position, tool.radius, style::ring_half_thickness, feather, batch_for(batches, true, style::pointer_ring));
  else if (tool.op() == StrokeOperator::removal && tool.radius > 0.0f)
    append_ring_quad(tool.position, tool.radius, style::ring_half_thickness, feather, batch_for(batches, true, style::eraser_ring));
  else if (tool.op() == StrokeOperator::posturing)
    append_ring_quad(tool.position, style::grab_ring_radius, 2.0f * style::ring_half_thickness, feather,
                     batch_for(batches, true, style::grab_ring));
}

void append_ghost(const Contour& ghost, float feather, std::vector<OverlayBatch>& batches) {
  std::vector<ShapeVertex>& out = batch_for(batches, false, opaque(style::ghost));
  std::vector<CentrePoint> line;
  for (const ContourLoop& loop : ghost.loops) {
    if (loop.points.size() < 2) continue;
    line.clear();
    for (const glm::vec2 p : loop.points) line.push_back({p, style::ghost_half_width});
    line.push_back(line.front());
    append_capsule_quads(line, feather, out);
  }
}

}  // namespace

std::vector<OverlayBatch> build_studio_overlay(const ecs::World& world, float feather) {
  std::vector<OverlayBatch> batches;
  if (const GhostContour* ghost = world.read_singleton<GhostContour>(); ghost != nullptr && !ghost->contour.loops.empty())
    append_ghost(ghost->contour, feather, batches);
  if (const Tool* tool = world.read_singleton<Tool>()) append_tool(*tool, feather, batches);
  const StudioView* view = world.read_singleton<StudioView>();
  const Skeleton* skeleton = world.read_singleton<Skeleton>();
  if (view == nullptr || skeleton == nullptr) return batches;
  LabelPlacer labels;
  const Contour* contour = world.read_singleton<Contour>();
  const ContourReading* reading = world.read_singleton<ContourReading>();
  const bool codons = view->show_codons && contour != nullptr && reading != nullptr && !skeleton->nodes.empty();
  if (codons) append_words(*contour, *reading, feather, labels, batches);
  if (view->show_skeleton) append_skeleton(*skeleton, feather, labels, batches);
  if (codons) append_codons(*contour, *reading, feather, labels, batches);
  return batches;
}

}  // namespace sks::render
