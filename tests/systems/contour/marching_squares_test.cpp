#include "systems/contour/marching_squares.hpp"

#include <gtest/gtest.h>

#include "tests/support/random_skeleton.hpp"

namespace sks::contour {
namespace {

double twice_signed_area(const std::vector<glm::dvec2>& loop) {
  double sum = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const glm::dvec2 a = loop[i];
    const glm::dvec2 b = loop[(i + 1) % loop.size()];
    sum += a.x * b.y - b.x * a.y;
  }
  return sum;
}

// Evaluating only the band around the iso-line must find the loops a full evaluation finds: the
// same parts and holes, the same shapes, up to tips thinner than a cell.
TEST(MarchingSquares, TheBandOnlyLatticeFindsTheSameLoopsAsTheFullOne) {
  for (const std::uint32_t edges : {10u, 50u, 200u, 1000u}) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
      const SkeletonField field(test::random_tree_skeleton(edges, seed));
      const double cell = 0.5 * field.min_weight();
      const auto band = march_squares(field, cell);
      const auto full = march_squares(field, cell, true);
      ASSERT_EQ(band.size(), full.size()) << edges << " edges, seed " << seed;
      for (std::size_t i = 0; i < band.size(); ++i) {
        const double a = twice_signed_area(band[i]);
        const double b = twice_signed_area(full[i]);
        EXPECT_EQ(a > 0.0, b > 0.0) << "same winding: outer stays outer, hole stays hole";
        EXPECT_NEAR(a, b, 0.01 * std::abs(b)) << edges << " edges, seed " << seed << ", loop " << i;
      }
    }
  }
}

TEST(MarchingSquares, LoopsKeepTheInsideOnTheLeft) {
  Skeleton s;
  s.nodes = {{{100, 100}, 20}, {{300, 100}, 20}};
  s.edges = {{0, 1, 0}};
  const auto loops = march_squares(SkeletonField(s), 10.0);
  ASSERT_EQ(loops.size(), 1u);
  double twice_area = 0.0;
  for (std::size_t i = 0; i < loops[0].size(); ++i) {
    const glm::dvec2 a = loops[0][i];
    const glm::dvec2 b = loops[0][(i + 1) % loops[0].size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  EXPECT_GT(twice_area, 0.0);
}

}  // namespace
}  // namespace sks::contour
