#include "systems/contour/region_topology.hpp"

#include <gtest/gtest.h>

#include "systems/contour/contour_extraction.hpp"
#include "tests/support/random_skeleton.hpp"

namespace sks::contour {
namespace {

struct Checked {
  RegionTopology marched;
  RegionTopology contour;
  double tolerance = 0.0;
};

// Marching squares over the block of nodes around `box`, and `loops` clipped to the same rim.
Checked check(const SkeletonField& field, const std::vector<ContourLoop>& loops, const AxisBox& box) {
  const LatticeFrame frame = field_lattice_frame(field, lattice_cell(field));
  glm::ivec2 first((box.lo - frame.origin) / frame.cell);
  first -= first % 2;
  const glm::ivec2 last((box.hi - frame.origin) / frame.cell);
  Checked c;
  c.marched = iso_line_topology(field, frame, first, last);
  c.contour = contour_topology(loops, c.marched.rim);
  c.tolerance = 2.0 * frame.cell;
  return c;
}

TEST(RegionTopology, AnExtractedContourHasTheStructureMarchingSquaresFindsInAnyBox) {
  const Skeleton s = test::random_tree_skeleton(200);
  const SkeletonField field(s);
  float spacing = 0.0f;
  const std::vector<ContourLoop> loops = extract_contour(field, spacing);
  int crossed = 0;
  for (double x = 300.0; x < 1000.0; x += 70.0)
    for (double y = 100.0; y < 600.0; y += 70.0) {
      const Checked c = check(field, loops, {{x, y}, {x + 120.0, y + 90.0}});
      EXPECT_TRUE(same_topology(c.contour, c.marched, c.tolerance)) << "box at " << x << "," << y;
      if (!c.marched.crossings.empty()) ++crossed;
    }
  EXPECT_GT(crossed, 10) << "most boxes cut the contour";
}

TEST(RegionTopology, PartsThatMergedJoinTheRimCrossingsDifferently) {
  Skeleton apart;
  apart.nodes = {{{400, 300}, 30}, {{800, 300}, 30}, {{400, 400}, 30}, {{800, 400}, 30}};
  apart.edges = {{0, 1, 0}, {2, 3, 0}};
  float spacing = 0.0f;
  const std::vector<ContourLoop> separate = extract_contour(SkeletonField(apart), spacing);
  ASSERT_EQ(separate.size(), 2u);
  Skeleton merged = apart;
  merged.nodes[2].position.y = 340.0f;
  merged.nodes[3].position.y = 340.0f;
  const SkeletonField field(merged);
  const AxisBox middle{{550, 250}, {650, 450}};
  const Checked c = check(field, separate, middle);
  EXPECT_EQ(c.contour.crossings.size(), 8u) << "two parts, each crossing both sides of the box twice";
  EXPECT_FALSE(same_topology(c.contour, c.marched, c.tolerance));
  EXPECT_TRUE(same_topology(contour_topology(extract_contour(field, spacing), c.marched.rim), c.marched, c.tolerance));
}

TEST(RegionTopology, ALoopWhollyInsideCountsAsAnOuterLoopOrAHole) {
  Skeleton ring;
  ring.nodes = {{{400, 200}, 20}, {{800, 200}, 20}, {{800, 500}, 20}, {{400, 500}, 20}};
  ring.edges = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  const SkeletonField field(ring);
  float spacing = 0.0f;
  const std::vector<ContourLoop> loops = extract_contour(field, spacing);
  const Checked c = check(field, loops, {{300, 100}, {900, 600}});
  EXPECT_TRUE(c.marched.crossings.empty());
  EXPECT_EQ(c.marched.outer_loops, 1);
  EXPECT_EQ(c.marched.holes, 1);
  EXPECT_TRUE(same_topology(c.contour, c.marched, c.tolerance));
  const std::vector<ContourLoop> outer_only{loops[0].hole ? loops[1] : loops[0]};
  EXPECT_FALSE(same_topology(contour_topology(outer_only, c.marched.rim), c.marched, c.tolerance));
}

// Two pieces crossing a 100 x 100 rim, as the topologies give them (partners by index).
RegionTopology two_pieces() {
  RegionTopology t;
  t.rim = {{0, 0}, {100, 100}};
  t.crossings = {{{20, 0}, 20.0, true, 3, 5000.0},
                 {{40, 0}, 40.0, false, 2, 900.0},
                 {{100, 40}, 140.0, true, 1, 900.0},
                 {{100, 80}, 180.0, false, 0, 5000.0}};
  return t;
}

TEST(RegionTopology, AGrazingPairOnlyOneSideSeesIsDropped) {
  // The first piece leaves at 60 along the lower edge and comes straight back in at 61.
  RegionTopology grazed;
  grazed.rim = {{0, 0}, {100, 100}};
  grazed.crossings = {{{20, 0}, 20.0, true, 2, 3000.0},  {{40, 0}, 40.0, false, 4, 900.0},
                      {{60, 0}, 60.0, false, 0, 3000.0}, {{61, 0}, 61.0, true, 5, 2000.0},
                      {{100, 40}, 140.0, true, 1, 900.0}, {{100, 80}, 180.0, false, 3, 2000.0}};
  EXPECT_TRUE(same_topology(grazed, two_pieces(), 6.0));
  EXPECT_TRUE(same_topology(two_pieces(), grazed, 6.0));
  EXPECT_FALSE(same_topology(grazed, two_pieces(), 0.5)) << "1 px apart is no graze at half a pixel";
}

TEST(RegionTopology, PiecesJoinedTheOtherWayDiffer) {
  RegionTopology crossed = two_pieces();
  crossed.crossings[0].partner = 1;
  crossed.crossings[1].partner = 0;
  crossed.crossings[2].partner = 3;
  crossed.crossings[3].partner = 2;
  EXPECT_FALSE(same_topology(crossed, two_pieces(), 6.0));
  RegionTopology moved = two_pieces();
  moved.crossings[2].at = 150.0;
  EXPECT_FALSE(same_topology(moved, two_pieces(), 6.0)) << "a crossing 10 px away is another crossing";
}

}  // namespace
}  // namespace sks::contour
