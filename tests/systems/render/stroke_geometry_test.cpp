#include "systems/render/stroke_geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace sks::render {
namespace {

Stroke stroke_through(std::initializer_list<glm::vec2> positions, float pressure = 1.0f, std::uint32_t sequence = 0) {
  Stroke stroke;
  stroke.sequence = sequence;
  for (const glm::vec2 p : positions) stroke.points.push_back({p, pressure, {0.0f, 0.0f}, 0});
  return stroke;
}

TEST(VisibleInkStrokes, AscendingSequenceWhateverThePoolOrder) {
  ecs::World world;
  for (const std::uint32_t sequence : {5u, 1u, 3u}) world.emplace<Stroke>(world.create(), stroke_through({{0, 0}}, 1.0f, sequence));
  Stroke hidden = stroke_through({{0, 0}}, 1.0f, 2);
  hidden.hidden = true;
  world.emplace<Stroke>(world.create(), hidden);
  Stroke eraser = stroke_through({{0, 0}}, 1.0f, 4);
  eraser.kind = StrokeKind::eraser;
  world.emplace<Stroke>(world.create(), eraser);

  const std::vector<const Stroke*> strokes = visible_ink_strokes(world);
  ASSERT_EQ(strokes.size(), 3u);
  EXPECT_EQ(strokes[0]->sequence, 1u);
  EXPECT_EQ(strokes[1]->sequence, 3u);
  EXPECT_EQ(strokes[2]->sequence, 5u);
}

TEST(VisibleInkStrokes, NoStrokePoolMeansNothing) {
  const ecs::World world;
  EXPECT_TRUE(visible_ink_strokes(world).empty());
}

TEST(SmoothCentreLine, PassesThroughEverySampleInOrder) {
  const Stroke stroke = stroke_through({{10, 10}, {40, 30}, {80, 10}, {120, 50}});
  const std::vector<CentrePoint> line = smooth_centre_line(stroke, 2.0f);
  std::size_t found = 0;
  for (const CentrePoint& p : line)
    if (found < stroke.points.size() && p.position == stroke.points[found].position) ++found;
  EXPECT_EQ(found, stroke.points.size());
  EXPECT_EQ(line.front().position, stroke.points.front().position);
  EXPECT_EQ(line.back().position, stroke.points.back().position);
}

TEST(SmoothCentreLine, StepsAreNoLongerThanAsked) {
  const Stroke stroke = stroke_through({{0, 0}, {100, 0}, {100, 100}});
  const std::vector<CentrePoint> line = smooth_centre_line(stroke, 2.0f);
  for (std::size_t i = 1; i < line.size(); ++i)
    EXPECT_LE(glm::distance(line[i - 1].position, line[i].position), 2.5f) << "step " << i;
}

TEST(SmoothCentreLine, StraightSamplesStayStraight) {
  const Stroke stroke = stroke_through({{0, 50}, {10, 50}, {60, 50}, {65, 50}});
  for (const CentrePoint& p : smooth_centre_line(stroke)) {
    EXPECT_FLOAT_EQ(p.position.y, 50.0f);
    EXPECT_GE(p.position.x, 0.0f);  // centripetal: no overshoot past the ends on uneven spacing
    EXPECT_LE(p.position.x, 65.0f);
  }
}

TEST(SmoothCentreLine, RadiusFollowsPressure) {
  Stroke stroke = stroke_through({{0, 0}, {20, 0}});
  stroke.points[0].pressure = 0.0f;
  stroke.points[1].pressure = 1.0f;
  const std::vector<CentrePoint> line = smooth_centre_line(stroke);
  EXPECT_FLOAT_EQ(line.front().radius, stroke_radius(stroke, 0.0f));
  EXPECT_FLOAT_EQ(line.back().radius, stroke_radius(stroke, 1.0f));
  EXPECT_TRUE(std::is_sorted(line.begin(), line.end(),
                             [](const CentrePoint& a, const CentrePoint& b) { return a.radius < b.radius; }));
}

TEST(SmoothCentreLine, RepeatedSamplesMergeIntoADot) {
  Stroke stroke = stroke_through({{5, 5}, {5, 5}, {5, 5}}, 0.2f);
  stroke.points[1].pressure = 0.9f;
  const std::vector<CentrePoint> line = smooth_centre_line(stroke);
  ASSERT_EQ(line.size(), 1u);
  EXPECT_FLOAT_EQ(line[0].radius, stroke_radius(stroke, 0.9f));
  EXPECT_TRUE(smooth_centre_line(Stroke{}).empty());
}

TEST(CapsuleQuads, CoverEveryPieceWithTwoTriangles) {
  const std::vector<CentrePoint> line = {{{0, 0}, 3.0f}, {{10, 0}, 4.0f}, {{10, 10}, 5.0f}};
  std::vector<ShapeVertex> vertices;
  append_capsule_quads(line, 1.0f, vertices);
  ASSERT_EQ(vertices.size(), 12u);
  // The first piece's quad reaches the largest radius plus the feather past both ends and sides.
  float min_x = 1e9f, max_x = -1e9f, min_y = 1e9f, max_y = -1e9f;
  for (std::size_t i = 0; i < 6; ++i) {
    min_x = std::min(min_x, vertices[i].position.x);
    max_x = std::max(max_x, vertices[i].position.x);
    min_y = std::min(min_y, vertices[i].position.y);
    max_y = std::max(max_y, vertices[i].position.y);
    EXPECT_EQ(vertices[i].start, glm::vec2(0, 0));
    EXPECT_EQ(vertices[i].end, glm::vec2(10, 0));
    EXPECT_EQ(vertices[i].radii, glm::vec2(3, 4));
  }
  EXPECT_FLOAT_EQ(min_x, -5.0f);
  EXPECT_FLOAT_EQ(max_x, 15.0f);
  EXPECT_FLOAT_EQ(min_y, -5.0f);
  EXPECT_FLOAT_EQ(max_y, 5.0f);
}

TEST(CapsuleQuads, ADotIsOneQuad) {
  std::vector<ShapeVertex> vertices;
  append_capsule_quads(std::vector<CentrePoint>{{{7, 8}, 2.0f}}, 0.5f, vertices);
  ASSERT_EQ(vertices.size(), 6u);
  EXPECT_EQ(vertices[0].start, vertices[0].end);
}

TEST(RingQuad, CarriesRadiusAndThickness) {
  std::vector<ShapeVertex> vertices;
  append_ring_quad({100, 200}, 6.0f, 0.75f, 1.0f, vertices);
  ASSERT_EQ(vertices.size(), 6u);
  EXPECT_EQ(vertices[0].start, glm::vec2(100, 200));
  EXPECT_EQ(vertices[0].radii, glm::vec2(6.0f, 0.75f));
}

}  // namespace
}  // namespace sks::render
