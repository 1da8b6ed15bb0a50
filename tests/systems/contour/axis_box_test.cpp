#include "systems/contour/axis_box.hpp"

#include <gtest/gtest.h>

namespace sks::contour {
namespace {

TEST(AxisBox, OverlappingBoxesAreUnitedAndSeparateOnesKept) {
  // a overlaps b only once b has grown by c; d is far from all of them.
  const AxisBox a{{0, 0}, {10, 10}};
  const AxisBox b{{20, 0}, {30, 10}};
  const AxisBox c{{8, 2}, {22, 4}};
  const AxisBox d{{100, 100}, {110, 110}};
  const std::vector<AxisBox> merged = merge_overlapping({a, b, d, c});
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].lo, glm::dvec2(0, 0));
  EXPECT_EQ(merged[0].hi, glm::dvec2(30, 10));
  EXPECT_EQ(merged[1].lo, d.lo);
  EXPECT_EQ(merged[1].hi, d.hi);
}

TEST(AxisBox, TouchingBoxesOverlap) {
  EXPECT_TRUE(AxisBox({{0, 0}, {10, 10}}).overlaps({{10, 0}, {20, 10}}));
  EXPECT_FALSE(AxisBox({{0, 0}, {10, 10}}).overlaps({{10.5, 0}, {20, 10}}));
  EXPECT_TRUE(AxisBox({{0, 0}, {10, 10}}).grown(1.0).contains({10.5, -0.5}));
}

}  // namespace
}  // namespace sks::contour
