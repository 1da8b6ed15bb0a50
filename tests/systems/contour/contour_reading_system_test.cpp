#include "systems/contour/contour_reading_system.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "components/contour.hpp"
#include "components/contour_reading.hpp"
#include "components/skeleton.hpp"
#include "systems/contour/contour_system.hpp"
#include "systems/contour/curvature_word.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::systems {
namespace {

std::string word_of(const LoopReading& loop) {
  std::string word;
  for (const CurvatureCodon& c : loop.codons) word += (word.empty() ? "" : " ") + codon_name(c);
  return word;
}

double threshold_of(const Skeleton& s) {
  float heaviest = 0.0f;
  for (const SkeletonNode& n : s.nodes) heaviest = std::max(heaviest, n.weight);
  return contour::codon_threshold(heaviest);
}

class ContourReadingSystem : public ::testing::Test {
 protected:
  void SetUp() override {
    Skeleton& s = world_.singleton<Skeleton>() = contour::initial_skeleton();
    s.nodes.push_back({{500, 200}, 30});  // a part grown straight up: two more extrema
    s.edges.push_back({0, 2, -1});
    ++s.revision;
    update_contour(world_);
  }
  ecs::World world_;
};

TEST_F(ContourReadingSystem, NothingWithoutAContour) {
  ecs::World empty;
  read_contour_curvature(empty);
  EXPECT_EQ(empty.read_singleton<ContourReading>(), nullptr);
}

TEST_F(ContourReadingSystem, EachLoopsCodonsAreItsWordAndLieOnItsExtrema) {
  read_contour_curvature(world_);
  const Contour& contour = *world_.read_singleton<Contour>();
  const ContourReading* reading = world_.read_singleton<ContourReading>();
  ASSERT_NE(reading, nullptr);
  ASSERT_EQ(reading->loops.size(), contour.loops.size());
  const double threshold = threshold_of(*world_.read_singleton<Skeleton>());
  for (std::size_t i = 0; i < contour.loops.size(); ++i) {
    EXPECT_EQ(word_of(reading->loops[i]), contour::curvature_word(contour.loops[i], threshold));
    const auto extrema = contour::curvature_extrema(contour::smoothed_curvature(contour.loops[i]), threshold);
    ASSERT_EQ(reading->loops[i].codons.size(), extrema.size());
    for (std::size_t k = 0; k < extrema.size(); ++k) EXPECT_EQ(reading->loops[i].codons[k].index, extrema[k].index);
  }
  EXPECT_GE(reading->loops.front().codons.size(), 6u) << "an ellipse's four and the new part's tip and neck";
}

TEST_F(ContourReadingSystem, ReadsAgainOnlyForAContourOfANewerSkeleton) {
  read_contour_curvature(world_);
  const std::uint64_t hash = world_.state_hash().combined;
  read_contour_curvature(world_);
  EXPECT_EQ(world_.state_hash().combined, hash) << "same contour: nothing written";

  Skeleton& s = world_.singleton<Skeleton>();
  s.nodes.back().position.y -= 80.0f;
  ++s.revision;
  update_contour(world_);
  read_contour_curvature(world_);
  EXPECT_EQ(world_.read_singleton<ContourReading>()->skeleton_revision, world_.read_singleton<Contour>()->skeleton_revision);
  EXPECT_NE(world_.state_hash().combined, hash);
}

}  // namespace
}  // namespace sks::systems
