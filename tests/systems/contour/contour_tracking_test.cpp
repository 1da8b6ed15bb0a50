#include "systems/contour/contour_tracking.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "systems/contour/dirty_region.hpp"
#include "systems/contour/skeleton_field.hpp"
#include "systems/studio/initial_shape.hpp"
#include "tests/support/random_skeleton.hpp"

namespace sks::contour {
namespace {

struct Tick {
  TrackingOutcome outcome = TrackingOutcome::tracked;
  std::size_t loops = 0;
  std::size_t holes = 0;
  std::size_t fresh_loops = 0;   // what a full extraction gives at this tick
  double worst_off_line = 0.0;   // pixels, at the samples
  double worst_chord_off = 0.0;  // pixels, at the chords' midpoints
};

// First-order distance from the iso-line.
double off_line(const SkeletonField& field, glm::dvec2 p) {
  const FieldSample f = field.sample(p);
  return std::abs(f.value - iso_value) / glm::length(f.gradient);
}

double worst_chord_off(const SkeletonField& field, const std::vector<ContourLoop>& loops) {
  double worst = 0.0;
  for (const ContourLoop& loop : loops)
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
      const glm::dvec2 next(loop.points[(i + 1) % loop.points.size()]);
      worst = std::max(worst, off_line(field, 0.5 * (glm::dvec2(loop.points[i]) + next)));
    }
  return worst;
}

// A stroke: node `tip` moves by `step` each tick and the contour follows it.
std::vector<Tick> stroke(Skeleton s, std::uint32_t tip, glm::vec2 step, int ticks) {
  Contour contour;
  contour.loops = extract_contour(SkeletonField(s), contour.spacing);
  contour.source_edges = source_edges(s);
  std::vector<Tick> result;
  for (int i = 0; i < ticks; ++i) {
    s.nodes[tip].position += step;
    const SkeletonField field(s);
    std::vector<ContourSourceEdge> edges = source_edges(s);
    Tick t;
    t.outcome = follow_skeleton_change(field, contour.source_edges, edges, contour);
    contour.source_edges = std::move(edges);
    t.loops = contour.loops.size();
    for (const ContourLoop& loop : contour.loops) {
      if (loop.hole) ++t.holes;
      for (const glm::vec2& p : loop.points) t.worst_off_line = std::max(t.worst_off_line, off_line(field, glm::dvec2(p)));
    }
    t.worst_chord_off = worst_chord_off(field, contour.loops);
    float spacing = 0.0f;
    t.fresh_loops = extract_contour(field, spacing).size();
    result.push_back(t);
  }
  return result;
}

int afresh(const std::vector<Tick>& ticks) {
  int n = 0;
  for (const Tick& t : ticks) n += t.outcome == TrackingOutcome::extracted_afresh ? 1 : 0;
  return n;
}

TEST(ContourTracking, AStrokeThatChangesNoTopologyNeverExtractsAfresh) {
  Skeleton grown = initial_skeleton();
  grown.nodes.push_back({{640, 300}, 60});
  grown.nodes.push_back({{640, 290}, 54});
  grown.edges.push_back({2, 3, 0});
  const std::vector<Tick> up = stroke(grown, 3, {0.0f, -2.0f}, 60);
  EXPECT_EQ(afresh(up), 0);
  for (const Tick& t : up) {
    EXPECT_EQ(t.loops, 1u);
    EXPECT_LT(t.worst_off_line, 0.02);
  }

  const Skeleton tree = test::random_tree_skeleton(100);
  const std::vector<Tick> sideways = stroke(tree, static_cast<std::uint32_t>(tree.nodes.size() - 1), {2.0f, 0.0f}, 20);
  EXPECT_EQ(afresh(sideways), 0);
  for (const Tick& t : sideways) EXPECT_EQ(t.loops, t.fresh_loops);
}

// A body, a separate part above it, and a branch from the body rising towards that part.
TEST(ContourTracking, ABranchGrowingIntoAnotherPartMergesTheLoopsAtTheTickAFullExtractionDoes) {
  Skeleton s;
  s.nodes = {{{400, 400}, 40}, {{800, 400}, 40}, {{600, 200}, 30}, {{700, 200}, 30}, {{600, 400}, 30}, {{600, 390}, 28}};
  s.edges = {{0, 1, 0}, {2, 3, 0}, {4, 5, 0}};
  const std::vector<Tick> ticks = stroke(s, 5, {0.0f, -2.0f}, 80);
  ASSERT_EQ(ticks.front().fresh_loops, 2u);
  ASSERT_EQ(ticks.back().fresh_loops, 1u) << "the branch reached the part above";
  std::size_t merged_at = ticks.size();
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_EQ(ticks[i].loops, ticks[i].fresh_loops) << "tick " << i;
    if (ticks[i].fresh_loops == 1 && merged_at == ticks.size()) merged_at = i;
  }
  ASSERT_LT(merged_at, ticks.size());
  EXPECT_EQ(ticks[merged_at].outcome, TrackingOutcome::extracted_afresh);
  EXPECT_EQ(afresh(ticks), 1) << "only the tick of the merge";
}

// A U of edges whose free end rises until it closes the ring.
TEST(ContourTracking, ABranchClosingARingOpensAHoleAtTheTickAFullExtractionDoes) {
  Skeleton s;
  s.nodes = {{{400, 300}, 25}, {{600, 300}, 25}, {{600, 500}, 25}, {{400, 500}, 25}, {{400, 470}, 25}};
  s.edges = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 4, 0}};
  const std::vector<Tick> ticks = stroke(s, 4, {0.0f, -2.0f}, 80);
  ASSERT_EQ(ticks.front().fresh_loops, 1u);
  ASSERT_EQ(ticks.back().fresh_loops, 2u);
  for (std::size_t i = 0; i < ticks.size(); ++i) EXPECT_EQ(ticks[i].loops, ticks[i].fresh_loops) << "tick " << i;
  EXPECT_EQ(ticks.back().holes, 1u);
  EXPECT_EQ(afresh(ticks), 1);
}

// A thin branch on a body whose tip swings sideways faster than tracking can follow (6 px a tick
// at a weight of 6): tracked alone, the contour cuts across it; checked, the ticks where the chords
// leave the iso-line are extracted afresh.
TEST(ContourTracking, ATipThatOutrunsTrackingIsExtractedAfresh) {
  Skeleton s;
  s.nodes = {{{400, 400}, 30}, {{700, 400}, 30}, {{550, 400}, 8}, {{550, 340}, 6}, {{550, 333}, 6}};
  s.edges = {{0, 1, 0}, {2, 3, 0}, {3, 4, 0}};
  const std::vector<Tick> ticks = stroke(s, 4, {6.0f, 0.0f}, 30);
  EXPECT_GT(afresh(ticks), 0);
  const double cell = lattice_cell(SkeletonField(s));
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_EQ(ticks[i].loops, ticks[i].fresh_loops) << "tick " << i;
    EXPECT_LT(ticks[i].worst_chord_off, cell) << "tick " << i;
  }

  Contour plain;
  plain.loops = extract_contour(SkeletonField(s), plain.spacing);
  for (int i = 0; i < 30; ++i) {
    s.nodes[4].position.x += 6.0f;
    track_contour(SkeletonField(s), plain);
  }
  EXPECT_GT(worst_chord_off(SkeletonField(s), plain.loops), 3.0 * cell) << "why the check looks at chords";
}

TEST(ContourTracking, AnUnchangedSkeletonIsTrackedWithoutACheck) {
  const Skeleton s = initial_skeleton();
  Contour contour;
  contour.loops = extract_contour(SkeletonField(s), contour.spacing);
  const std::vector<ContourSourceEdge> edges = source_edges(s);
  EXPECT_EQ(follow_skeleton_change(SkeletonField(s), edges, edges, contour), TrackingOutcome::tracked);
  EXPECT_EQ(contour.loops.size(), 1u);
}

}  // namespace
}  // namespace sks::contour
