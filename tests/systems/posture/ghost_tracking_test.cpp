#include "systems/posture/ghost_tracking.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "systems/contour/contour_extraction.hpp"
#include "systems/posture/beam_chain.hpp"

namespace sks::posture {
namespace {

// A body, a neck and head (the branch, head first: 3, 2, 1) and two long ears on the head.
Skeleton animal() {
  Skeleton s;
  s.nodes = {{{450, 420}, 60}, {{650, 420}, 60}, {{760, 300}, 25}, {{820, 230}, 22}, {{790, 120}, 8}, {{880, 130}, 8}};
  s.edges = {{0, 1, 0}, {1, 2, -1}, {2, 3, -1}, {3, 4, -2}, {3, 5, -2}};
  return s;
}

float distance_to(const std::vector<ContourLoop>& loops, glm::vec2 p) {
  float best = 1e9f;
  for (const ContourLoop& loop : loops)
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
      const glm::vec2 a = loop.points[i];
      const glm::vec2 b = loop.points[(i + 1) % loop.points.size()];
      const glm::vec2 ab = b - a;
      const float t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
      best = std::min(best, glm::distance(p, a + t * ab));
    }
  return best;
}

class GhostTracking : public ::testing::Test {
 protected:
  void SetUp() override {
    ghost_.loops = contour::extract_contour(contour::SkeletonField(base_), ghost_.spacing);
    details_ = find_details(base_, branch_);
    for (const std::uint32_t n : branch_) posture_.push_back(base_.nodes[n].position);
    widths_ = {22.0f, 25.0f, 60.0f};
  }

  // One tick of the drag: the head pushed by `push`.
  GhostTrackingCounts drag(glm::vec2 push) {
    const std::vector<glm::vec2> next = bend_chain(posture_, widths_, push);
    const GhostTrackingCounts counts = follow_posture({base_, branch_, details_, posture_, next}, ghost_);
    posture_ = next;
    return counts;
  }

  Skeleton base_ = animal();
  std::vector<std::uint32_t> branch_{3, 2, 1};
  std::vector<Detail> details_;
  std::vector<glm::vec2> posture_;
  std::vector<float> widths_;
  Contour ghost_;
};

TEST_F(GhostTracking, FarFromTheDragNothingIsEvaluatedAndTheEarsRideAlong) {
  const Contour before = ghost_;
  const GhostTrackingCounts counts = drag({6, 6});
  EXPECT_GT(counts.kept, 100u) << "the body's far side";
  EXPECT_GT(counts.carried, 20u) << "the ears' tips";
  // The neck's heavy base reaches far over the body, so most of the outline is evaluated; the
  // rest is not.
  EXPECT_LT(counts.projected, 0.85 * static_cast<double>(counts.projected + counts.kept + counts.carried));
  // Kept samples are the very same points.
  std::size_t same = 0;
  for (const glm::vec2 p : before.loops[0].points)
    if (p.x < 520.0f) {
      EXPECT_LT(distance_to(ghost_.loops, p), 1e-4f);
      ++same;
    }
  EXPECT_GT(same, 50u);
}

TEST_F(GhostTracking, TheGhostIsTheContourOfThePostureAfterManyTicks) {
  for (int i = 0; i < 15; ++i) drag({5, 4});
  const Skeleton posed = pose_skeleton(base_, branch_, posture_, details_);
  float spacing = 0.0f;
  const std::vector<ContourLoop> fresh = contour::extract_contour(contour::SkeletonField(posed), spacing);
  ASSERT_EQ(fresh.size(), ghost_.loops.size());
  float worst = 0.0f;
  for (const ContourLoop& loop : ghost_.loops)
    for (const glm::vec2 p : loop.points) worst = std::max(worst, distance_to(fresh, p));
  EXPECT_LT(worst, 0.3f) << "every ghost sample lies on the posed shape's contour";
  // And the ghost covers it: no stretch of the fresh contour is far from the ghost.
  for (const ContourLoop& loop : fresh)
    for (std::size_t i = 0; i < loop.points.size(); i += 5) EXPECT_LT(distance_to(ghost_.loops, loop.points[i]), 1.5f);
}

TEST_F(GhostTracking, ALongDragBackAndForthKeepsTheSampleCount) {
  const std::size_t start = ghost_.loops[0].points.size();
  for (int i = 0; i < 400; ++i) drag(i % 2 == 0 ? glm::vec2(3, 2) : glm::vec2(-3, -2));
  EXPECT_NEAR(static_cast<double>(ghost_.loops[0].points.size()), static_cast<double>(start), 0.02 * static_cast<double>(start))
      << "resampling the moving runs every tick must not add samples";
}

TEST_F(GhostTracking, AStillPostureChangesNothing) {
  const Contour before = ghost_;
  const GhostTrackingCounts counts = follow_posture({base_, branch_, details_, posture_, posture_}, ghost_);
  EXPECT_EQ(counts.projected, 0u);
  EXPECT_EQ(counts.carried, 0u) << "nothing moved, so nothing is carried either";
  EXPECT_EQ(ghost_.loops[0].points, before.loops[0].points);
}

}  // namespace
}  // namespace sks::posture
