#include "systems/contour/curvature_word.hpp"

#include <gtest/gtest.h>

#include "systems/contour/contour_extraction.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::contour {
namespace {

ContourLoop outer_loop(const Skeleton& s) {
  float spacing = 0.0f;
  auto loops = extract_contour(SkeletonField(s), spacing);
  EXPECT_EQ(loops.size(), 1u);
  return loops.empty() ? ContourLoop{} : loops[0];
}

double heaviest(const Skeleton& s) {
  double w = 0.0;
  for (const SkeletonNode& n : s.nodes) w = std::max(w, static_cast<double>(n.weight));
  return w;
}

TEST(CurvatureWord, TheInitialEllipseReadsMPlusMPlus) {
  const Skeleton s = initial_skeleton();
  EXPECT_EQ(curvature_word(outer_loop(s), codon_threshold(heaviest(s))), "M+ m+ M+ m+");
}

TEST(CurvatureWord, TheWordDoesNotChangeWithScale) {
  Skeleton small;
  small.nodes = {{{600, 360}, 9}, {{628, 360}, 9}};
  small.edges = {{0, 1, 0}};
  EXPECT_EQ(curvature_word(outer_loop(small), codon_threshold(heaviest(small))), "M+ m+ M+ m+");
}

TEST(CurvatureWord, ABentShapeHasAnIndentation) {
  // A V: the inside of the bend is concave (m-), the tips and the outer corner are convex (M+).
  Skeleton v;
  v.nodes = {{{400, 200}, 30}, {{600, 500}, 30}, {{800, 200}, 30}};
  v.edges = {{0, 1, 0}, {1, 2, 0}};
  const std::string word = curvature_word(outer_loop(v), codon_threshold(heaviest(v)));
  EXPECT_NE(word.find("m-"), std::string::npos) << word;
  EXPECT_EQ(word.rfind("M+", 0), 0u) << "the word starts at the global maximum: " << word;
}

TEST(CurvatureWord, CurvatureIsPositiveOnConvexParts) {
  const ContourLoop loop = outer_loop(initial_skeleton());
  for (const double k : smoothed_curvature(loop)) EXPECT_GT(k, 0.0);
}

}  // namespace
}  // namespace sks::contour
