#include "systems/contour/marching_lattice.hpp"

#include <gtest/gtest.h>

#include "tests/support/random_skeleton.hpp"

namespace sks::contour {
namespace {

// A block starting on even nodes must see what the whole lattice sees there, so a check near a
// change agrees with a full extraction; only its rim, where the block has no neighbours to infer
// from, is evaluated rather than inferred, with the same sides.
TEST(MarchingLattice, ABlockTakesTheWholeLatticesSidesAndLinks) {
  const SkeletonField field(test::random_tree_skeleton(300, 2));
  const LatticeFrame frame = field_lattice_frame(field, 0.5 * field.min_weight());
  const MarchingLattice whole(field, frame, {0, 0}, frame.columns, frame.rows);
  const glm::ivec2 first(frame.columns / 4 / 2 * 2, frame.rows / 3 / 2 * 2);  // even, in from the edges
  const int columns = frame.columns / 3;
  const int rows = frame.rows / 2;
  const MarchingLattice block(field, frame, first, columns, rows);
  int inside = 0;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < columns; ++x) {
      ASSERT_EQ(block.node_position(x, y), whole.node_position(first.x + x, first.y + y));
      ASSERT_EQ(block.inside(x, y), whole.inside(first.x + x, first.y + y)) << x << "," << y;
      inside += block.inside(x, y) ? 1 : 0;
    }
  EXPECT_GT(inside, 0);
  EXPECT_LT(inside, columns * rows);

  const std::vector<std::uint32_t> block_links = block.links();
  const std::vector<std::uint32_t> whole_links = whole.links();
  const auto whole_id = [&](std::uint32_t id) {
    const std::uint32_t node = id / 2;
    const std::uint32_t x = node % static_cast<std::uint32_t>(columns) + static_cast<std::uint32_t>(first.x);
    const std::uint32_t y = node / static_cast<std::uint32_t>(columns) + static_cast<std::uint32_t>(first.y);
    return 2 * (y * static_cast<std::uint32_t>(frame.columns) + x) + id % 2;
  };
  int linked = 0;
  for (std::uint32_t id = 0; id < block_links.size(); ++id) {
    if (block_links[id] == no_crossing) continue;
    ++linked;
    EXPECT_EQ(whole_id(block_links[id]), whole_links[whole_id(id)]);
    EXPECT_EQ(block.crossing(id), whole.crossing(whole_id(id)));
  }
  EXPECT_GT(linked, 10);
}

}  // namespace
}  // namespace sks::contour
