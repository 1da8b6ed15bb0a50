#include "systems/contour/contour_extraction.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "systems/studio/initial_shape.hpp"
#include "tests/support/random_skeleton.hpp"

namespace sks::contour {
namespace {

std::vector<ContourLoop> extract(const Skeleton& s, float* spacing_out = nullptr) {
  float spacing = 0.0f;
  auto loops = extract_contour(SkeletonField(s), spacing);
  if (spacing_out != nullptr) *spacing_out = spacing;
  return loops;
}

void expect_on_iso_line(const SkeletonField& field, const ContourLoop& loop, double tolerance_px) {
  for (const glm::vec2& p : loop.points) {
    const FieldSample s = field.sample(glm::dvec2(p));
    ASSERT_LT(std::abs(s.value - iso_value) / glm::length(s.gradient), tolerance_px) << p.x << "," << p.y;
  }
}

TEST(ContourExtraction, ASegmentsShapeIsAsThickAsItsWeight) {
  for (const float weight : {8.0f, 30.0f, 90.0f}) {
    Skeleton s;
    s.nodes = {{{100, 360}, weight}, {{100 + 20 * weight, 360}, weight}};
    s.edges = {{0, 1, 0}};
    const auto loops = extract(s);
    ASSERT_EQ(loops.size(), 1u);
    float half_thickness = 0.0f;
    for (const glm::vec2& p : loops[0].points)
      if (std::abs(p.x - (100 + 10 * weight)) < 2.0f * weight) half_thickness = std::max(half_thickness, std::abs(p.y - 360));
    EXPECT_NEAR(half_thickness, weight, 0.02f * weight) << "weight " << weight;
  }
}

TEST(ContourExtraction, TheInitialOvalIsOneOuterLoopOnTheIsoLine) {
  const Skeleton s = initial_skeleton();
  const SkeletonField field(s);
  float spacing = 0.0f;
  const auto loops = extract_contour(field, spacing);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_FALSE(loops[0].hole);
  EXPECT_GT(signed_area(loops[0].points), 0.0);
  EXPECT_LE(spacing, 2.0f);
  expect_on_iso_line(field, loops[0], 0.01);
  const auto [left, right] = std::minmax_element(loops[0].points.begin(), loops[0].points.end(),
                                                 [](glm::vec2 a, glm::vec2 b) { return a.x < b.x; });
  EXPECT_NEAR((left->x + right->x) / 2, 640.0f, 0.5f) << "centred in the canvas";
  EXPECT_GT(right->x - left->x, 2 * initial_half_length) << "reaches past the skeleton's ends";
  for (std::size_t i = 0; i < loops[0].points.size(); ++i) {
    const float gap = glm::length(loops[0].points[i] - loops[0].points[(i + 1) % loops[0].points.size()]);
    ASSERT_NEAR(gap, spacing, 0.2f) << "uniform arc-length samples";
  }
}

TEST(ContourExtraction, SeparatePartsAndHolesAreSeparateLoops) {
  Skeleton two;
  two.nodes = {{{200, 200}, 20}, {{400, 200}, 20}, {{200, 500}, 20}, {{400, 500}, 20}};
  two.edges = {{0, 1, 0}, {2, 3, 0}};
  const auto parts = extract(two);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_FALSE(parts[0].hole);
  EXPECT_FALSE(parts[1].hole);

  Skeleton ring;  // a square of edges around an empty middle
  ring.nodes = {{{400, 200}, 20}, {{800, 200}, 20}, {{800, 500}, 20}, {{400, 500}, 20}};
  ring.edges = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  const SkeletonField field(ring);
  float spacing = 0.0f;
  const auto loops = extract_contour(field, spacing);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(std::count_if(loops.begin(), loops.end(), [](const ContourLoop& l) { return l.hole; }), 1);
  for (const ContourLoop& loop : loops) expect_on_iso_line(field, loop, 0.02);
}

TEST(ContourExtraction, ABranchingSkeletonStaysOnTheIsoLine) {
  const Skeleton s = test::random_tree_skeleton(100);
  const SkeletonField field(s);
  float spacing = 0.0f;
  const auto loops = extract_contour(field, spacing);
  ASSERT_FALSE(loops.empty());
  EXPECT_FLOAT_EQ(spacing, static_cast<float>(std::min(2.0, 0.3 * field.min_weight())))
      << "the spacing follows the smallest feature";
  for (const ContourLoop& loop : loops) expect_on_iso_line(field, loop, 0.05);
}

TEST(ContourExtraction, AnEmptySkeletonHasNoContour) { EXPECT_TRUE(extract(Skeleton{}).empty()); }

}  // namespace
}  // namespace sks::contour

#include "engine/core/state_hasher.hpp"

namespace sks::contour {
namespace {

// The contour is simulation state: every build (g++ -O2, clang++ -O0) must extract the very same
// floats. The constant was printed by the g++ -O2 build; CI runs this test under both.
TEST(ContourExtraction, IsBitIdenticalInEveryBuild) {
  StateHasher h;
  for (const std::uint32_t edges : {1u, 100u, 400u}) {
    const Skeleton s = edges == 1 ? initial_skeleton() : test::random_tree_skeleton(edges, edges);
    float spacing = 0.0f;
    for (const ContourLoop& loop : extract_contour(SkeletonField(s), spacing))
      for (const glm::vec2& p : loop.points) h.add_f32_pair(p.x, p.y);
    h.add_f32(spacing);
  }
  EXPECT_EQ(h.finish(), 0xbf48d7669a2727c5ull) << std::hex << h.finish();
}


TEST(ContourTracking, FollowsAGrowingBranchTickByTick) {
  Skeleton s = initial_skeleton();
  s.nodes.push_back({{640, 300}, 60});
  s.nodes.push_back({{640, 290}, 54});
  s.edges.push_back({2, 3, 0});
  Contour tracked;
  tracked.loops = extract_contour(SkeletonField(s), tracked.spacing);
  // The tip rises 2 px a tick, as a pen stroke would drag it.
  for (int tick = 0; tick < 60; ++tick) {
    s.nodes[3].position.y -= 2.0f;
    const SkeletonField field(s);
    track_contour(field, tracked);
    ASSERT_EQ(tracked.loops.size(), 1u);
    expect_on_iso_line(field, tracked.loops[0], 0.02);
  }
  float spacing = 0.0f;
  const auto fresh = extract_contour(SkeletonField(s), spacing);
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_NEAR(signed_area(tracked.loops[0].points), signed_area(fresh[0].points), 0.002 * signed_area(fresh[0].points))
      << "tracking ends where a full extraction would";
}

}  // namespace
}  // namespace sks::contour
